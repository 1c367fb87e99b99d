:- module(plocrl_objects,
          [ scene_objects/3,            % +Scene, -Objects, +Options
            classify_objects/4,         % +Scene, +Theory, +Options, -Classified
            object_crop_regions/3,      % +Scene, +Object, -Regions
            object_crops/3,             % +Scene, +Objects, -RegionSets
            scene_region_boxes/2,       % +Scene, -Boxes
            box_iou/3,                  % +Box1, +Box2, -IoU
            objects_picture/4,          % +Scene, +Labelled, +Caption, +File
            decision_option/1           % ?Option
          ]).
:- autoload(library(error), [must_be/2, domain_error/2, existence_error/2]).
:- autoload(library(lists), [member/2, nth1/3, append/3]).
:- autoload(library(apply), [include/3, maplist/3, maplist/4, foldl/4]).
:- autoload(library(option), [option/3]).
:- use_module(library(plocrl), [scene_id/2, segment/2]).
:- use_module(objects_native,
              [ scene_region_boxes_native/2, scene_objects_native/3,
                scene_crop_regions_native/3
              ]).
:- use_module(render_native, [render_objects_native/4]).
:- use_module(support_native, [support_scene_native/2]).
:- use_module(library(plocrl/classify), [classify_regions/4]).
:- use_module(library(plocrl/proof_timer), [in_proof_timer/2]).

/** <module> Objects of a cluttered scene: what stands on the support, split by touch

A table-top frame (a UW RGB-D Scenes desk) holds many objects; the
learned classes describe one object each (a turntable crop). This
library splits a scene into object candidates, each a region set that a
theory can classify as it classifies a crop (library(plocrl/classify)'s
classify_regions/4):

  1. The support plane: library(plocrl/support) finds the largest
     near-horizontal region under the others (the desk top) with the
     regions coplanar with it.
  2. The regions above it: neither support nor background (the far
     planes library(plocrl/support) finds behind a depth jump: the
     wall), their mass between
     min_height (default 1 cm: a region lying in the plane is table) and
     max_height (50 cm: over the tallest object of the datasets) above
     the plane, and their lowest points no more than 3 cm below it (a
     wall or the floor runs past the desk's edge, below its plane).
  3. Connected components of those regions by adjacency (the contacts
     of cpp/core/adjacency.hpp, as library(plocrl/adjacency)'s
     adjacent/2: a shared boundary on the grid, close in depth there,
     at least 5 contact pixels), so that two objects apart in depth or
     in the image are two candidates, and the faces of one box one.
  4. A component is an object when it stands on the support (its lowest
     point within contact (5 cm) of the plane: a shelf over the desk does
     not), its largest extent (rs_size1/2) is at most max_extent (60 cm)
     and its area (rs_area/2) at least min_area (10 cm²: sensor speckle
     is not an object).

Steps 2 to 4 run in C++ in one pass (cpp/core/scene_objects.hpp): the
regions' cached points are projected back onto the camera's grid, so the
frame is not loaded again (library(plocrl/adjacency) loads it again to
find every region's pixels, which for a 640x480 frame costs more than
segmenting it).

Each object is object(N, Regions, box(Top, Bottom, Left, Right)): N
counts from 1 in the order of the boxes' left edges, Regions its regions
in number order, the box its pixels' rows and columns on the camera's
full frame, 1-based and inclusive (the UW RGB-D Scenes annotations'
convention, bboxes.csv), from its points projected through the scene's
camera model.

The segmentation must be the one the theory was learned with (camera,
min_region_base, step: library(plocrl/classify)'s theory_scene_options/2),
or the candidates' sizes and region counts mean something else than the
training examples'.
*/

%!  scene_objects(+Scene, -Objects, +Options) is det.
%
%   Objects are the object candidates of Scene (a scene term or id), as
%   described above, sorted by their boxes' left edges. Options:
%   min_height(M), max_height(M), contact(M), max_extent(M), min_area(M2)
%   as above (metres, square metres).
%
%   @error existence_error(support_plane, Id) when the scene has no
%   support plane (a frame of a wall, a crop without table).
%   @error domain_error(object_options, Options) for a value that is not
%   a number.

scene_objects(Scene, Objects, Options) :-
    must_be(list, Options),
    scene_id(Scene, Id),
    option(min_height(MinH), Options, 0.01),
    option(max_height(MaxH), Options, 0.5),
    option(contact(Contact), Options, 0.05),
    option(max_extent(MaxE), Options, 0.6),
    option(min_area(MinA), Options, 0.001),
    (   maplist(number, [MinH, MaxH, Contact, MaxE, MinA])
    ->  true
    ;   domain_error(object_options, Options)
    ),
    support_scene_native(Id, support_scene(Seed, _, _, _, _)),
    (   Seed =:= 0 -> existence_error(support_plane, Id) ; true ),
    scene_objects_native(
        Id, params(MinH, MaxH, 0.03, Contact, MaxE, MinA), Found),
    foldl(number_object(Id), Found, Objects, 1, _).

number_object(Id, object(Ns, Box), object(N, Regions, Box), N, N1) :-
    N1 is N + 1,
    maplist(region_of(Id), Ns, Regions).

region_of(Id, N, r(Id, N)).

%!  classify_objects(+Scene, +Theory, +Options, -Classified) is det.
%
%   Finds Scene's objects (scene_objects/3, its options among Options)
%   and decides each one's class with Theory as library(plocrl/classify)
%   decides a crop's (classify_regions/4; its options time_limit(S) and
%   none(Rule) among Options). Classified is a list of
%   classified(Object, Class, Clause, Bindings, Quality), one per object
%   in the order of scene_objects/3, Class `unknown` and Clause `none`
%   when no clause decides.
%
%   The region set decided on is, by option example(crop) (the default),
%   the object's crop (object_crop_regions/3): a theory learned from
%   turntable crops learned each class from every region of a crop, the
%   strip of table and the wall behind the object included, and its
%   sizes and counts are those of such sets. example(object) takes the
%   object's own regions. On the table_1 desk, with the recommended
%   theory, the crop is right on 70.3 % of the cereal boxes and mugs
%   found, the object's own regions on 76.6 % (its curved tests meet
%   fewer of the table's and the neighbours' faces; `./plocrl bench
%   scenes`, and with `--example object`).

classify_objects(Scene, Theory, Options, Classified) :-
    option(example(Example), Options, crop),
    (   memberchk(Example, [crop, object]) -> true ; domain_error(object_example, Example) ),
    scene_objects(Scene, Objects, Options),
    (   Example == crop
    ->  scene_id(Scene, Id),
        crops(Id, Objects, Sets)
    ;   findall(Rs, member(object(_, Rs, _), Objects), Sets)
    ),
    % one alarm for all the objects' proofs (library(plocrl/proof_timer)),
    % each proof limited as classify_regions/4 limits it
    option(time_limit(Limit), Options, 10),
    include(decision_option, Options, DOs),
    in_proof_timer(Limit, maplist(classify_object(Theory, DOs), Objects, Sets, Classified)).

classify_object(Theory, DOs, Object, Regions, classified(Object, Class, Clause, Bindings, Q)) :-
    classify_regions(Regions, Theory, DOs, decision(Class, Clause, Bindings, Q, _)).

%!  object_crop_regions(+Scene, +Object, -Regions) is det.
%
%   Regions are what a crop of Object's box would hold: the object's
%   regions and every other region of Scene whose box lies inside the
%   object's box (a strip of the table, a piece of the wall), in number
%   order. Object as scene_objects/3 gives it.

object_crop_regions(Scene, Object, Regions) :-
    scene_id(Scene, Id),
    crops(Id, [Object], [Regions]).

%!  object_crops(+Scene, +Objects, -RegionSets) is det.
%
%   object_crop_regions/3 of each of Objects, in one pass over the
%   scene's regions.

object_crops(Scene, Objects, Sets) :-
    must_be(list, Objects),
    scene_id(Scene, Id),
    crops(Id, Objects, Sets).

% One foreign call for all the objects' crops, with their own regions
% (a region of the object sticking out of the box is still in its crop).
crops(Id, Objects, Crops) :-
    findall(B, member(object(_, _, B), Objects), Boxes),
    scene_crop_regions_native(Id, Boxes, Inside),
    maplist(crop_set(Id), Objects, Inside, Crops).

crop_set(Id, object(_, Own, _), Ns, Regions) :-
    maplist(region_of(Id), Ns, Rs),
    append(Own, Rs, All),
    sort(All, Regions).

%!  decision_option(?Option) is nondet.
%
%   Option is one of classify_regions/4's (time_limit(S), none(Rule)).
decision_option(time_limit(_)).
decision_option(none(_)).

%!  scene_region_boxes(+Scene, -Boxes) is det.
%
%   Boxes are box(Top, Bottom, Left, Right) of regions 1..n of Scene, its
%   points projected through the scene's camera model onto the full
%   frame, 1-based inclusive pixels, clamped to the frame; box(0,0,0,0)
%   for a region without a point in front of the camera.

scene_region_boxes(Scene, Boxes) :-
    scene_id(Scene, Id),
    scene_region_boxes_native(Id, Boxes).

%!  box_iou(+Box1, +Box2, -IoU) is det.
%
%   The intersection over union of two boxes box(Top, Bottom, Left,
%   Right), inclusive pixel bounds: 0.0 for boxes that do not overlap.
%
%   ==
%   ?- box_iou(box(1, 10, 1, 10), box(6, 15, 1, 10), I).
%   I = 0.3333333333333333.
%   ==

box_iou(box(T1, B1, L1, R1), box(T2, B2, L2, R2), IoU) :-
    H is max(0, min(B1, B2) - max(T1, T2) + 1),
    W is max(0, min(R1, R2) - max(L1, L2) + 1),
    I is H * W,
    A1 is (B1 - T1 + 1) * (R1 - L1 + 1),
    A2 is (B2 - T2 + 1) * (R2 - L2 + 1),
    U is A1 + A2 - I,
    (   U > 0 -> IoU is I / U ; IoU = 0.0 ).

%!  objects_picture(+Scene, +Labelled, +Caption, +File) is det.
%
%   Writes the PNG picture of Scene's objects to File, atomically: the
%   depth in grey, each object's regions tinted, its box and its label
%   drawn (cpp/core/render_boxes.hpp), Caption (lines) below. Labelled is
%   a list of Object-Label, Object as scene_objects/3 gives it. The frame
%   is segmented again to find the regions' pixels.

objects_picture(Scene, Labelled, Caption, File) :-
    must_be(list, Labelled),
    must_be(list, Caption),
    must_be(atom, File),
    scene_id(Scene, Id),
    maplist(picture_object, Labelled, Os),
    render_objects_native(Id, Os, Caption, File).

picture_object(object(_, Regions, _)-Label, object(Ns, Label)) :-
    findall(N, member(r(_, N), Regions), Ns).

%@ ?- scene_open('../shared/data/uw-scenes/table_1/table_1_60_depth.png', S,
%@               [camera(kinect), min_region_base(10)]),
%@    scene_objects(S, Os, []), length(Os, N).

:- multifile prolog:error_message//1.

prolog:error_message(existence_error(support_plane, Id)) -->
    [ 'no support plane (a table) found in scene ~w, so no object stands on one'-[Id] ].
