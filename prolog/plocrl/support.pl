:- module(plocrl_support,
          [ support/1,                  % +Region
            background/1,               % +Region
            object_region/1,            % +Region
            region_role/2,              % +Region, -Role
            object_regions/3,           % +SceneId, +Regions, -ObjectRegions
            on_support/1,               % +Region
            height_above_support/2,     % +Region, ?HeightBin
            angle_to_support/2,         % +Region, ?AngleBin
            support_height/2,           % +Region, -Metres
            support_scene/2,            % +SceneId, -Info
            support_flush/0,
            support_statistics/2,       % -Computed, -Held
            height_bin/1                % ?HeightBin
          ]).
:- autoload(library(apply), [include/3, exclude/3, maplist/2]).
:- autoload(library(error), [must_be/2, domain_error/2, type_error/2]).
:- autoload(library(lists), [member/2, nth1/3]).
:- use_module(scenes, [region_ref/3]).
:- use_module(features, [anglebin/1]).
:- use_module(support_native,
              [ support_role_native/2, support_roles_native/2,
                support_value_native/3, support_scene_native/2,
                support_cache_flush_native/0, support_cache_statistics_native/2
              ]).

/** <module> Support and background: the object apart from the table and the wall

A crop of a single object (uw-objects has no masks) or a table-top
frame holds, beside the object, the plane it stands on and far planes
behind it. This library gives every region of a scene one role:

  - `support`: the largest near-horizontal region that lies under the
    other regions (the table, the desk top), with the regions coplanar
    with it;
  - `background`: a region behind the object across a depth
    discontinuity (a wall, the room behind the turntable);
  - `object`: every other region.

The rule and the reason for each threshold are in cpp/core/support.hpp
(classify_support). It is computed in C++ on the first query about a
scene and kept with it (library(plocrl/cache): a scene dropped from the
cache is classified again when it comes back).

Two ways to use it in learning (lever 1 of the ablation): drop the support and
background from each example's region set (object_regions/3), or keep
them and mark them, with support/1, background/1, object_region/1 and
the relations of a region to the support (on_support/1,
height_above_support/2, angle_to_support/2) in the modes
(specs/config5_support.b).

Errors (all region predicates): as library(plocrl/features):
instantiation_error, type_error(region, R), existence_error(scene, Id),
existence_error(region, r(Id, N)), and the file errors of loading.
*/

		 /*******************************
		 *            ROLES             *
		 *******************************/

%!  region_role(+Region, -Role) is det.
%
%   Role is `object`, `support` or `background`.

region_role(R, Role) :-
    support_role_native(R, Role0),
    Role = Role0.

%!  support(+Region) is semidet.
%!  background(+Region) is semidet.
%!  object_region(+Region) is semidet.
%
%   True if Region's role is `support`, `background`, resp. `object`.
%   One foreign call each (the learner asks them on every example).

support(R) :- support_role_native(R, support).
background(R) :- support_role_native(R, background).
object_region(R) :- support_role_native(R, object).

%!  object_regions(+SceneId, +Regions, -ObjectRegions) is det.
%
%   ObjectRegions is Regions without the support and background regions,
%   in the order of Regions. If that would leave nothing (a crop that is
%   all table and wall, or a segmentation that found only those), it is
%   Regions without the support; if that is empty too, Regions itself:
%   an example never loses all its regions. Regions is a list of regions
%   of scene SceneId (`[]` gives `[]`).
%
%   @error type_error(list, Regions), type_error(atom, SceneId).
%   @error domain_error(region_of_scene(SceneId), R) for a region of
%   another scene.

object_regions(Id, Regions, Objects) :-
    must_be(atom, Id),
    must_be(list, Regions),
    maplist(region_of_scene(Id), Regions),
    (   Regions == []
    ->  Objects = []
    ;   support_roles_native(Id, Roles),
        include(has_role(Roles, object), Regions, Objects0),
        (   Objects0 \== []
        ->  Objects = Objects0
        ;   exclude(has_role(Roles, support), Regions, Objects1),
            (   Objects1 \== []
            ->  Objects = Objects1
            ;   Objects = Regions
            )
        )
    ).

region_of_scene(Id, R) :-
    region_ref(R, Id1, _),
    (   Id1 == Id
    ->  true
    ;   domain_error(region_of_scene(Id), R)
    ).

% A region number past the scene's count raises as the features do.
has_role(Roles, Role, r(Id, N)) :-
    (   nth1(N, Roles, Role0)
    ->  Role0 == Role
    ;   support_role_native(r(Id, N), _)   % raises existence_error
    ).

		 /*******************************
		 *     RELATIONS TO SUPPORT     *
		 *******************************/

%!  support_height(+Region, -Metres) is semidet.
%
%   Metres is the signed height of Region's mass above the support plane
%   (positive on the object's side). Fails if the scene has no support.

support_height(R, H) :-
    support_value_native(R, mass_height, H).

%!  on_support(+Region) is semidet.
%
%   True if Region is an object region whose lowest points (the 2nd
%   percentile of its points' heights) are within 2 cm of the support
%   plane: it touches the support (the contact tolerance of
%   cpp/core/support.hpp). Fails if the scene has no support.

on_support(R) :-
    support_role_native(R, object),
    support_value_native(R, base_height, H),
    abs(H) =< 0.02.

%!  height_above_support(+Region, ?Bin) is semidet.
%
%   Bin is the height bin of Region's mass above the support plane:
%   centres every 5 cm from -10 to 50 cm, half-width 2.5 cm, named like
%   `'15 ± 2.5 cm'`; heights past either end take the end bin. Fails if
%   the scene has no support. The bins are ours: 5 cm is about the
%   smallest object of the datasets (a ball), 50 cm over the tallest.
%
%   @error type_error(height_bin, Bin), domain_error(height_bin, Bin) for
%   a bound Bin that is not a height bin.

height_above_support(R, Bin) :-
    check_height_bin(Bin),
    support_height(R, H),
    height_bin_of(H, Bin0),
    Bin = Bin0.

height_bin_of(H, Bin) :-
    Cm is H * 100,
    C0 is round(Cm / 5) * 5,
    C is max(-10, min(50, C0)),
    height_bin_name(C, Bin).

height_bin_name(C, Bin) :-
    format(atom(Bin), '~d ± 2.5 cm', [C]).

%!  height_bin(?Bin) is nondet.
%
%   Bin is a height bin of height_above_support/2 (an ALEPH type).

height_bin(Bin) :-
    (   var(Bin)
    ->  between(-2, 10, K),
        C is K * 5,
        height_bin_name(C, Bin)
    ;   atom(Bin),
        height_bin_table(Bin)
    ).

:- dynamic height_bin_table/1.
:- forall(( between(-2, 10, K), C is K * 5, height_bin_name(C, B) ),
          assertz(height_bin_table(B))).

check_height_bin(Bin) :-
    (   var(Bin)
    ->  true
    ;   \+ atom(Bin)
    ->  type_error(height_bin, Bin)
    ;   height_bin_table(Bin)
    ->  true
    ;   domain_error(height_bin, Bin)
    ).

%!  angle_to_support(+Region, ?AngleBin) is semidet.
%
%   AngleBin is the angle bin (library(plocrl/features)) of the angle
%   between Region's normal, turned to the side the camera sees, and the
%   support's up: `'0 ± 15'` for a face looking up as the support does,
%   `'90 ± 15'` for an upright face. Fails if the scene has no support.
%   Unlike normal_spherical_phi/2 it does not change with the camera's
%   tilt.
%
%   @error type_error(anglebin, Bin), domain_error(anglebin, Bin) for a
%   bound Bin that is not an angle bin.

angle_to_support(R, Bin) :-
    (   var(Bin)
    ->  true
    ;   \+ atom(Bin)
    ->  type_error(anglebin, Bin)
    ;   anglebin(Bin)
    ->  true
    ;   domain_error(anglebin, Bin)
    ),
    support_value_native(R, angle, A),
    angle_bin_of(A, Bin0),
    Bin = Bin0.

% The nearest of the paper's angle centres 0, 22.5, ..., 180 (4.4); the
% angle here is 0..180, so only the non-negative bins occur.
angle_bin_of(A, Bin) :-
    K is round(A / 22.5),
    C is K * 22.5,
    (   C =:= round(C)
    ->  Ci is round(C), format(atom(Bin), '~d ± 15', [Ci])
    ;   format(atom(Bin), '~1f ± 15', [C])
    ).

		 /*******************************
		 *        SCENES, CACHE         *
		 *******************************/

%!  support_scene(+SceneId, -Info) is det.
%
%   Info is a dict `support{seed:Seed, up:up(X,Y,Z), offset:D, core:Core,
%   object_depth:Near-Far, roles:Roles}`: the region the support plane
%   was fitted to (0 if the scene has no support), the plane `up . p + D
%   = 0` with `up` its unit normal toward the object's side (camera
%   frame), the object's core region and its depth interval in metres,
%   and the roles of regions 1..n.

support_scene(Id, Info) :-
    must_be(atom, Id),
    support_scene_native(Id, support_scene(Seed, Up, D, Core, depth(Near, Far))),
    support_roles_native(Id, Roles),
    Info = support{seed:Seed, up:Up, offset:D, core:Core, object_depth:Near-Far, roles:Roles}.

%!  support_flush is det.
%
%   Forgets every scene's classification (tests call it in their setup).

support_flush :-
    support_cache_flush_native.

%!  support_statistics(-Computed, -Held) is det.
%
%   Computed: scenes classified since the library was loaded; Held:
%   classifications kept now.

support_statistics(Computed, Held) :-
    support_cache_statistics_native(Computed, Held).

%@ ?- scene_open('../shared/data/uw-objects/cereal_box/cereal_box_1/cereal_box_1_1_11_depthcrop.png',
%@               _, [camera(kinect), min_region_base(10)]),
%@    segment(cereal_box_1_1_11, Rs), length(Rs, N),
%@    object_regions(cereal_box_1_1_11, Rs, Os), length(Os, No).
%@ N = 58, No = 42.
