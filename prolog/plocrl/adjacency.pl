:- module(plocrl_adjacency,
          [ adjacent/2,                 % +Region1, +Region2
            convex/2,                   % +Region1, +Region2
            concave/2,                  % +Region1, +Region2
            edge_kind/3,                % +Region1, +Region2, ?Kind
            adjacent_regions/2,         % +Region, -Regions
            adjacency_contacts/3,       % +Region1, +Region2, -Count
            edge_elevation/3,           % +Region1, +Region2, -Degrees
            adjacency_flush/0,
            adjacency_statistics/2      % -Computed, -Held
          ]).
:- autoload(library(error), [domain_error/2, type_error/2]).
:- use_module(adjacency_native,
              [ adjacency_contacts_native/3, adjacency_edge_native/3,
                adjacency_neighbours_native/2, adjacency_shape_native/3,
                adjacency_flush_native/0, adjacency_statistics_native/2
              ]).

/** <module> Adjacency and edge convexity: which parts touch, and how

The paper relates two regions by the angle between their normals and by
where their bounding boxes lie, whether or not they touch. These
predicates say which regions of a scene share a boundary, and whether the
edge between two touching planes bulges out (a box's outside edge) or
folds in (a stair's inner corner, a desk against a wall), so that a rule
can ask for "two faces that meet convexly" on any box, whatever its size.

  - adjacent/2: the two regions share a boundary on the organized grid
    (boundary pixels of one within 3 pixels of the other, across a seam of
    up to 2 unassigned pixels) and are close in depth there, in at least 5
    such pixels; a region and the wall seen behind it across a depth jump
    are not adjacent. The rule and its thresholds are in
    cpp/core/adjacency.hpp.
  - convex/2, concave/2: the two regions are adjacent, their normals
    differ by at least 15 degrees (angle/3), and next to their edge (each
    region's points within 12 pixels of it) they lie behind each other's
    planes (convex), resp. in front (concave): the elevations of each seen
    from the other (edge_elevation/3) sum to less than -6 degrees (more
    than 6) and neither is above 3 degrees (below -3). When they disagree
    the edge is neither; the narrow strips along a crease, whose points
    lie on the edge of the face beside them, still count
    (cpp/core/convexity.hpp compares this with the usual tests).

Computed on the first query about a scene (its frame is loaded again for
the grid, all its contacts found at once) and cached with the scene's
segmentation; adjacency_flush/0 drops the tables. Pair predicates fail for
regions of two scenes and for a region with itself, as the paper's.

Errors: as library(plocrl/features): instantiation_error for an unbound
region, type_error(region, X), existence_error(scene, Id),
existence_error(region, r(Id, N)); type_error(edge_kind, K) /
domain_error(edge_kind, K) for a bound Kind that is not one.
*/

%!  adjacent(+Region1, +Region2) is semidet.
%
%   Region1 and Region2 are regions of one scene that touch. Commutative.

adjacent(R1, R2) :-
    adjacency_edge_native(R1, R2, _).

%!  convex(+Region1, +Region2) is semidet.
%!  concave(+Region1, +Region2) is semidet.
%
%   Region1 and Region2 are adjacent and the edge between them is convex,
%   resp. concave. Commutative.

convex(R1, R2) :-
    adjacency_edge_native(R1, R2, convex).
concave(R1, R2) :-
    adjacency_edge_native(R1, R2, concave).

%!  edge_kind(+Region1, +Region2, ?Kind) is semidet.
%
%   Region1 and Region2 are adjacent and Kind is their edge: `convex`,
%   `concave` or `neither` (near-parallel planes, or planes whose masses
%   disagree).
%
%   @error type_error(edge_kind, Kind), domain_error(edge_kind, Kind) for
%   a bound Kind that is not one of the three.

edge_kind(R1, R2, Kind) :-
    (   var(Kind)
    ->  true
    ;   \+ atom(Kind)
    ->  type_error(edge_kind, Kind)
    ;   memberchk(Kind, [convex, concave, neither])
    ->  true
    ;   domain_error(edge_kind, Kind)
    ),
    adjacency_edge_native(R1, R2, Kind).

%!  adjacent_regions(+Region, -Regions) is det.
%
%   Regions are the regions adjacent to Region, by number.
%
%   ==
%   ?- adjacent_regions(r(table_1_60, 1), Rs).
%   ==

adjacent_regions(R, Rs) :-
    adjacency_neighbours_native(R, Rs).

%!  adjacency_contacts(+Region1, +Region2, -Count) is semidet.
%
%   Count is the number of boundary pixels of either region that touch
%   the other (the raw value adjacent/2 compares with 5); 0 for regions of
%   one scene that do not touch.

adjacency_contacts(R1, R2, N) :-
    adjacency_contacts_native(R1, R2, N).

%!  edge_elevation(+Region1, +Region2, -Degrees) is semidet.
%
%   Degrees (-90..90) is the elevation of Region2 above Region1's plane,
%   Region1's normal turned toward the camera, each region taken at the
%   mean of its points next to their edge: negative when Region2 lies
%   behind the plane. The raw value of the convexity test; fails for
%   regions that do not touch (adjacency_contacts/3 is 0).

edge_elevation(R1, R2, E) :-
    adjacency_shape_native(R1, R2, shape(E, _, _)).

%!  adjacency_flush is det.
%
%   Forgets every scene's adjacency table (tests call it in their setup).

adjacency_flush :-
    adjacency_flush_native.

%!  adjacency_statistics(-Computed, -Held) is det.
%
%   Computed: scenes whose table was computed since the library was
%   loaded; Held: tables kept now.

adjacency_statistics(Computed, Held) :-
    adjacency_statistics_native(Computed, Held).

%@ ?- scene_open('data/uw-objects/cereal_box/cereal_box_1/cereal_box_1_1_105_depthcrop.png',
%@               _, [min_region_base(10)]),
%@    Front = r(cereal_box_1_1_105, 8), Side = r(cereal_box_1_1_105, 17),
%@    findall(K, ( between(1, 38, K), convex(Front, r(cereal_box_1_1_105, K)),
%@                 convex(r(cereal_box_1_1_105, K), Side) ), Strips),
%@    concave(Front, r(cereal_box_1_1_105, 33)).
%@ Strips = [19, 30].
