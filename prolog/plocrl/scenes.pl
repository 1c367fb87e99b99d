:- module(plocrl_scenes,
          [ scene_open/3,               % +File, -Scene, +Options
            scene_register/3,           % +Id, +File, +Options
            scene_unregister/1,         % +Id
            load_scene_manifest/1,      % +File
            scene_registered/3,         % ?Id, ?File, ?Options
            scene_id/2,                 % +Scene, -Id
            segment/2,                  % +Scene, -Regions
            scene_region_count/2,       % +Scene, -Count
            scene_input_default/3,      % +Scene, -Kind, -MinRegionBase
            scene_input_defaults/2,     % +IdOptions, -Counts
            region/1,                   % ?Region
            region_ref/3                % +Region, -SceneId, -N
          ]).
:- autoload(library(apply), [maplist/2, maplist/3, foldl/4]).
:- autoload(library(error),
            [ must_be/2, instantiation_error/1, type_error/2, domain_error/2,
              existence_error/2
            ]).
:- autoload(library(lists), [member/2, clumped/2]).
:- autoload(library(option), [option/2]).
:- use_module(input_file, [must_be_regular_file/1]).
:- use_module(scenes_native,
              [ scene_register_native/3, scene_forget_native/1,
                scene_spec_native/3, scene_ids_native/1, scene_load_native/2,
                scene_registered_native/1,
                scene_blob_native/2, scene_blob_id_native/2,
                scene_id_from_path_native/2, scene_input_default_native/3
              ]).

/** <module> Scenes: depth frames opened, registered and segmented

A scene is one depth frame (PNG, PGM or PCD) with the options it is
segmented under. Its id is an atom derived from the file name
(`table_1_60`, DESIGN.md "Terms"), and its regions are `r(Id, N)`, N
counting from 1 in segmentation order.

The registry maps scene ids to files and options. A scene is loaded and
segmented the first time anything asks for its regions or features, so
that a region term read from an example file, `r(ball_1_1_10, 3)`,
resolves by itself once its scene is registered (scene_register/3 or a
manifest of `scene(Id, File, Options)` terms, load_scene_manifest/1).
Segmentations are cached in memory and on disk (see library(plocrl/cache)).

Options of scene_open/3 and scene_register/3 (the core's defaults
otherwise):

  - camera(+Name): `kinect` (default), `xtion` or `sr3000`
  - step(+N): keep every N-th column and row; xstep(+N), ystep(+N) set one
  - loc(+File): the crop's `_loc.txt` (found beside a `_depthcrop` file)
  - mask(+File): a mask image, nonzero keeps a pixel
  - max_range(+Metres): drop points farther than this
  - angle(+Degrees): the region-growing angle threshold
  - distance_threshold(+Bool): use the neighbour distance threshold
  - min_region_base(+N): the minimum region size base (report 3.2);
    without it a crop (loc(File), or the `_loc.txt` beside an
    `X_depthcrop` image) gets 10, the object default of the report's
    section 7.1, and any other frame 175, the planar default
  - smoothing(+Bool): smooth normals before growing
  - preset(+Name): a named segmentation parameter set, `default` or
    `kinect_far` (Kinect / Xtion frames with planes out to 3 m: normal
    radius 7, distance factor 12; cpp/core/segment_presets.hpp), applied
    once the camera is known; `kinect_far` with camera(sr3000) is a
    domain error
  - normal_radius(+N): the normal window half-size, an integer 1..15
    (default 3); wins over the preset's
  - distance_factor(+F): the neighbour distance threshold is F times the
    mean point spacing, F > 0 (default 4); wins over the preset's
  - id(+Atom): the scene id, instead of the one derived from the file
  - colour(+File): accepted and ignored (the colour companion, for
    pictures)
*/

:- multifile aleph:propagate_error/1.

%   An example naming a scene nobody registered makes every proof of the
%   ILP engine fail, and the search would learn the examples as ground
%   facts: the engine (library(aleph)) raises this error instead of
%   counting it as failure, as it does every other error of a feature.
aleph:propagate_error(error(existence_error(scene, _), _)).

%!  scene_open(+File, -Scene, +Options) is det.
%
%   Registers File under its scene id (or id(Id) of Options), loads and
%   segments it now, and unifies Scene with a handle that prints as
%   `<plocrl_scene>(Id)`. Every predicate taking a Scene also takes the
%   id atom. Opening the same file with the same options again reuses
%   the cached segmentation. A handle names its id: opening the file again
%   under other options re-registers the id, and earlier handles then
%   see the new segmentation; give id(Id) to keep both.
%
%   Without min_region_base(N) the frame gets the base of its kind (a
%   crop 10, a full frame 175), and an informational message says which
%   it got. A frame that keeps no region gives a warning.
%
%   @error existence_error(file, File) if File does not exist.
%   @error domain_error(scene_file, File) if File cannot be read as a
%   frame; the context carries the core's reason.
%   @error domain_error(scene_option, Option) for an unknown option.
%   @error domain_error(segmentation_preset, Name) for an unknown preset,
%   or for `kinect_far` with a camera other than kinect or xtion.
%
%   ==
%   ?- scene_open('../shared/data/uw-scenes/table_1/table_1_60_depth.png',
%                 S, [camera(kinect)]).
%   S = <plocrl_scene>(table_1_60).
%   ==

scene_open(File, Scene, Options) :-
    must_be(list, Options),
    scene_file_(File, Path),
    (   option(id(Id0), Options)
    ->  must_be(atom, Id0),
        Id = Id0
    ;   scene_id_from_path_native(Path, Id)
    ),
    (   scene_registered_native(Id) -> Known = true ; Known = false ),
    scene_register_(Id, Path, Options),
    % A frame that cannot be loaded is not left registered (region/1 would
    % trip over it), unless the id was registered before.
    catch(scene_load_native(Id, _Count), Error,
          (   Known == true
          ->  throw(Error)
          ;   scene_forget_native(Id),
              throw(Error)
          )),
    scene_say_default_(Id, Path, Options),
    scene_blob_native(Id, Scene).

% The default is chosen in the foreign layer, by the frame's kind; it is
% said here, once per opening, unless the caller chose the base.
scene_say_default_(Id, Path, Options) :-
    scene_load_native(Id, Count),
    scene_input_default_native(Id, Kind, Base0),
    base_number_(Base0, Base),
    file_base_name(Path, Name),
    (   option(min_region_base(_), Options)
    ->  true
    ;   print_message(informational, plocrl(input_default(Name, Kind, Base)))
    ),
    (   Count =:= 0
    ->  print_message(warning, plocrl(no_regions(Id, Base)))
    ;   true
    ).

:- multifile prolog:message//1.

prolog:message(plocrl(input_default(Name, Kind, Base))) -->
    { input_kind_text_(Kind, Text, Default) },
    [ '~w is a ~w: min region base ~w (~w default)'-[Name, Text, Base, Default] ].
prolog:message(plocrl(input_defaults(Counts))) -->
    input_defaults_lines_(Counts).
prolog:message(plocrl(no_regions(Id, Base))) -->
    [ 'scene ~w has no regions (min region base ~w)'-[Id, Base] ].

% 10 rather than 10.0, as the segment tool says it.
base_number_(Base0, Base) :-
    (   float(Base0), Base0 =:= truncate(Base0) -> Base is truncate(Base0) ; Base = Base0 ).

input_defaults_lines_([]) --> [].
input_defaults_lines_([count(Kind, Base, N)|Cs]) -->
    { input_kind_text_(Kind, Text, Default),
      (   N =:= 1
      ->  Format = '~d frame is a ~w: min region base ~w (~w default)', What = Text
      ;   Format = '~d frames are ~ws: min region base ~w (~w default)', What = Text
      ) },
    [ Format-[N, What, Base, Default] ],
    (   { Cs == [] } -> [] ; [nl] ),
    input_defaults_lines_(Cs).

input_kind_text_(crop, 'UW crop', object).
input_kind_text_(full_frame, 'full frame', planar).
input_kind_text_(point_cloud, 'point cloud', planar).

%!  scene_input_default(+Scene, -Kind, -MinRegionBase) is det.
%
%   Kind is the input kind of Scene, `crop` (placed in the full frame by
%   a crop location), `full_frame` or `point_cloud`, and MinRegionBase
%   the minimum region base its segmentation uses: its min_region_base
%   option, else the kind's default (10 for a crop, 175 otherwise).
%
%   @error existence_error(scene, Id) for an unregistered scene.
%
%   ==
%   ?- scene_register(b, 'data/uw-objects/ball/ball_1/ball_1_1_15_depthcrop.png', []),
%      scene_input_default(b, Kind, Base).
%   Kind = crop, Base = 10.0.
%   ==

scene_input_default(Scene, Kind, Base) :-
    scene_id(Scene, Id),
    scene_input_default_native(Id, Kind, Base).

%!  scene_input_defaults(+IdOptions, -Counts) is det.
%
%   The defaults a set of registered scenes got: IdOptions is a list of
%   Id-Options (the options each was registered with); Counts is a list
%   of count(Kind, Base, N), one per kind and base, in standard order,
%   for the scenes whose options set no min_region_base: N of them are
%   of Kind and got Base (an integer when whole). A tool says these once
%   per run; message plocrl(input_defaults(Counts)) says them.
%
%   @error existence_error(scene, Id) for an unregistered scene.

scene_input_defaults(IdOptions, Counts) :-
    must_be(list, IdOptions),
    findall(Kind-Base,
            ( member(Id-Options, IdOptions),
              \+ memberchk(min_region_base(_), Options),
              scene_input_default_native(Id, Kind, Base0),
              base_number_(Base0, Base) ),
            Pairs0),
    msort(Pairs0, Pairs),
    clumped(Pairs, Clumps),
    findall(count(Kind, Base, N), member((Kind-Base)-N, Clumps), Counts).

%!  scene_register(+Id, +File, +Options) is det.
%
%   Records that scene Id is File segmented under Options (as
%   scene_open/3), without loading it. Registering an Id again with the
%   same file and options keeps its cached segmentation; with other ones
%   it replaces the entry and drops what was cached for it.
%
%   @error existence_error(file, File) if File does not exist.

:- det(scene_register/3).

scene_register(Id, File, Options) :-
    must_be(atom, Id),
    must_be(list, Options),
    scene_file_(File, Path),
    scene_register_(Id, Path, Options).

scene_register_(Id, Path, Options) :-
    options_params(Options, Params),
    check_preset_camera_(Params),
    scene_register_native(Id, Path, Params).

%!  scene_unregister(+Id) is det.
%
%   Removes scene Id from the registry and its segmentation from the
%   memory cache. True if Id was not registered.

:- det(scene_unregister/1).

scene_unregister(Id) :-
    must_be(atom, Id),
    scene_forget_native(Id).

%!  load_scene_manifest(+File) is det.
%
%   Registers every scene of a manifest: a file of `scene(Id, File,
%   Options).` terms, as the dataset tools write them. A relative File in
%   the manifest is relative to the manifest's folder. Nothing is loaded.
%
%   @error existence_error(file, File) for a missing manifest or a
%   missing frame named in it.
%   @error domain_error(manifest_entry, Term) for a term other than
%   scene/3.
%   @error domain_error(regular_file, File) for a manifest that is a
%   folder, FIFO or device (library(plocrl/input_file)).

:- det(load_scene_manifest/1).

load_scene_manifest(File) :-
    scene_file_(File, Manifest),           % a regular file, or an error
    file_directory_name(Manifest, Dir),
    setup_call_cleanup(
        open(Manifest, read, In, [encoding(utf8)]),
        read_manifest_(In, Entries),
        close(In)),
    maplist(check_manifest_entry_, Entries),
    maplist(register_manifest_entry_(Dir), Entries).

read_manifest_(In, Entries) :-
    read_term(In, Term, []),
    (   Term == end_of_file
    ->  Entries = []
    ;   Entries = [Term|Rest],
        read_manifest_(In, Rest)
    ).

check_manifest_entry_(Term) :-
    (   Term = scene(Id, File, Options),
        atom(Id), ( atom(File) ; string(File) ), is_list(Options)
    ->  true
    ;   domain_error(manifest_entry, Term)
    ).

register_manifest_entry_(Dir, scene(Id, File, Options)) :-
    absolute_file_name(File, Path, [relative_to(Dir)]),
    scene_register(Id, Path, Options).

%!  scene_registered(?Id, ?File, ?Options) is nondet.
%
%   True when scene Id is registered as File (an absolute path) with
%   Options, the options that differ from the core's defaults, in a
%   fixed order.

scene_registered(Id, File, Options) :-
    (   atom(Id)
    ->  scene_registered_native(Id)
    ;   scene_ids_native(Ids),
        member(Id, Ids)
    ),
    scene_spec_native(Id, File0, Params),
    File = File0,
    params_options(Params, Options).

%!  scene_id(+Scene, -Id) is det.
%
%   Id is the id atom of Scene, a scene handle or an id atom.
%
%   @error type_error(scene, Scene) if Scene is neither.

scene_id(Scene, Id) :-
    (   var(Scene)
    ->  instantiation_error(Scene)
    ;   blob(Scene, plocrl_scene)
    ->  scene_blob_id_native(Scene, Id)
    ;   atom(Scene)
    ->  Id = Scene
    ;   type_error(scene, Scene)
    ).

%!  segment(+Scene, -Regions) is det.
%
%   Regions is the list of the regions of Scene, `r(Id, N)` for N = 1..Count
%   in segmentation order. Loads and segments the scene on first use.
%
%   @error existence_error(scene, Id) for an id that is not registered.
%
%   ==
%   ?- segment(table_1_60, Rs).
%   Rs = [r(table_1_60, 1), r(table_1_60, 2)|...].
%   ==

segment(Scene, Regions) :-
    scene_id(Scene, Id),
    scene_load_native(Id, Count),
    findall(r(Id, N), between(1, Count, N), Regions).  % [] for no region

%!  scene_region_count(+Scene, -Count) is det.
%
%   Count is the number of regions of Scene.

scene_region_count(Scene, Count) :-
    scene_id(Scene, Id),
    scene_load_native(Id, Count).

%!  region(?Region) is nondet.
%
%   True when Region is `r(Id, N)`, a region of a registered scene (the
%   ALEPH type `region`). With Region bound it checks it (loading its
%   scene); unbound, it enumerates the regions of every registered scene,
%   loading each. A term that is no region fails; a region of a scene
%   nobody registered raises, so that the ILP engine stops on examples
%   whose scenes are missing instead of rejecting every region silently.
%
%   @error existence_error(scene, Id) for r(Id, N) with Id not registered.

region(Region) :-
    (   nonvar(Region),
        Region = r(Id, N),
        atom(Id),
        integer(N)
    ->  (   scene_registered_native(Id) -> true ; existence_error(scene, Id) ),
        scene_load_native(Id, Count),
        between(1, Count, N)
    ;   Region = r(Id, N)
    ->  scene_ids_native(Ids),
        member(Id, Ids),
        scene_load_native(Id, Count),
        between(1, Count, N)
    ).

%!  region_ref(+Region, -SceneId, -N) is det.
%
%   Checks the shape of a region term and takes it apart. The region's
%   existence is checked by the feature that uses it.
%
%   @error instantiation_error if Region or a part of it is unbound.
%   @error type_error(region, Region) if Region is not `r(Atom, Integer)`.

region_ref(Region, Id, N) :-
    (   var(Region)
    ->  instantiation_error(Region)
    ;   Region = r(Id, N)
    ->  (   ( var(Id) ; var(N) )
        ->  instantiation_error(Region)
        ;   atom(Id), integer(N)
        ->  true
        ;   type_error(region, Region)
        )
    ;   type_error(region, Region)
    ).

		 /*******************************
		 *            OPTIONS           *
		 *******************************/

% The native layer takes the options as one term with a fixed argument per
% parameter; `default` leaves the core's default.
%   scene_params(Camera, XStep, YStep, Loc, Mask, MaxRange, Angle,
%                DistanceThreshold, MinRegionBase, Smoothing, Preset,
%                NormalRadius, DistanceFactor)

options_params(Options, Params) :-
    Params0 = scene_params(default, default, default, default, default,
                           default, default, default, default, default,
                           default, default, default),
    foldl(option_param_, Options, Params0, Params).

option_param_(Option, P0, P) :-
    (   var(Option)
    ->  instantiation_error(Option)
    ;   option_arg_(Option, Arg, Value)
    ->  P0 =.. [F|Args0],
        set_args_(Arg, Value, Args0, Args),
        P =.. [F|Args]
    ;   ignored_option_(Option)
    ->  P = P0
    ;   domain_error(scene_option, Option)
    ).

set_args_([], _, Args, Args).
set_args_([I|Is], Value, Args0, Args) :-
    set_nth1_(I, Args0, Value, Args1),
    set_args_(Is, Value, Args1, Args).

set_nth1_(1, [_|T], V, [V|T]) :- !.
set_nth1_(I, [H|T0], V, [H|T]) :-
    I1 is I - 1,
    set_nth1_(I1, T0, V, T).

% Options that do not change the segmentation: the id (used by
% scene_open/3) and the colour companion the dataset tools pass on for
% pictures.
ignored_option_(id(_)).
ignored_option_(colour(_)).

% option_arg_(+Option, -ArgIndices, -Value): validates one option.
option_arg_(camera(C), [1], C) :-
    must_be(atom, C),
    (   memberchk(C, [kinect, xtion, sr3000]) -> true ; domain_error(camera, C) ).
option_arg_(step(N), [2,3], N) :-
    must_be(positive_integer, N).
option_arg_(xstep(N), [2], N) :-
    must_be(positive_integer, N).
option_arg_(ystep(N), [3], N) :-
    must_be(positive_integer, N).
option_arg_(loc(F), [4], Path) :-
    scene_file_(F, Path).
option_arg_(mask(F), [5], Path) :-
    scene_file_(F, Path).
option_arg_(max_range(M), [6], V) :-
    must_be(number, M),
    (   M > 0 -> V is float(M) ; domain_error(positive_number, M) ).
option_arg_(angle(D), [7], V) :-
    must_be(number, D),
    (   D > 0, D < 180 -> V is float(D) ; domain_error(angle_threshold, D) ).
option_arg_(distance_threshold(B), [8], B) :-
    must_be(boolean, B).
option_arg_(min_region_base(N), [9], V) :-
    must_be(number, N),
    (   N >= 0 -> V is float(N) ; domain_error(min_region_base, N) ).
option_arg_(smoothing(B), [10], B) :-
    must_be(boolean, B).
option_arg_(preset(Name), [11], Name) :-
    must_be(atom, Name),
    (   memberchk(Name, [default, kinect_far])
    ->  true
    ;   domain_error(segmentation_preset, Name)
    ).
option_arg_(normal_radius(N), [12], N) :-
    must_be(integer, N),
    (   between(1, 15, N) -> true ; domain_error(normal_radius, N) ).
option_arg_(distance_factor(F), [13], V) :-
    must_be(number, F),
    (   F > 0 -> V is float(F) ; domain_error(distance_factor, F) ).

% kinect_far is measured on Kinect noise only (segment_presets.hpp); the
% camera may come after the preset in the list, hence checked on the whole.
check_preset_camera_(Params) :-
    arg(1, Params, Camera0),
    arg(11, Params, Preset),
    (   Camera0 == default -> Camera = kinect ; Camera = Camera0 ),
    (   Preset == kinect_far,
        \+ memberchk(Camera, [kinect, xtion])
    ->  format(string(Msg), "preset kinect_far is for kinect or xtion frames, not ~w",
               [Camera]),
        throw(error(domain_error(segmentation_preset, kinect_far), context(_, Msg)))
    ;   true
    ).

% The options that are not the default, back from a params term.
params_options(Params, Options) :-
    Params =.. [_|Args],
    Names = [camera, xstep, ystep, loc, mask, max_range, angle,
             distance_threshold, min_region_base, smoothing, preset,
             normal_radius, distance_factor],
    foldl(param_option_, Names, Args, Options, []).

param_option_(Name, Value, Os0, Os) :-
    (   Value == default
    ->  Os0 = Os
    ;   Option =.. [Name, Value],
        Os0 = [Option|Os]
    ).

% An existing regular file, made absolute so that later lazy loads do not
% depend on the working directory.
scene_file_(File, Path) :-
    (   var(File)
    ->  instantiation_error(File)
    ;   \+ ( atom(File) ; string(File) )
    ->  type_error(file_path, File)
    ;   must_be_regular_file(File),
        absolute_file_name(File, Path, [access(read), file_errors(fail)])
    ->  true
    ;   existence_error(file, File)
    ).

%@ ?- scene_open('data/uw-scenes/table_1/table_1_60_depth.png', S, []),
%@    segment(S, Rs), length(Rs, N).
%@ S = <plocrl_scene>(table_1_60),
%@ Rs = [r(table_1_60, 1), r(table_1_60, 2), r(table_1_60, 3)|...],
%@ N = 34.
