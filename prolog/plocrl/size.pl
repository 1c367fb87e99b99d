:- module(plocrl_size,
          [ % single regions, raw (metres, m²)
            region_extent/3,            % +Region, +Which, -Value
            region_size1/2,             % +Region, -Metres
            region_size2/2,             % +Region, -Metres
            region_size3/2,             % +Region, -Metres
            region_area/2,              % +Region, -SquareMetres
            % region sets, raw
            rs_extent/3,                % +RegionSet, +Which, -Value
            rs_size1/2,                 % +RegionSet, -Metres
            rs_size2/2,                 % +RegionSet, -Metres
            rs_size3/2,                 % +RegionSet, -Metres
            rs_area/2,                  % +RegionSet, -SquareMetres
            rs_regions/2,               % +RegionSet, -Count
            % binned (centimetres)
            region_size1_bin/2,         % +Region, ?SizeBin
            region_size2_bin/2,         % +Region, ?SizeBin
            region_size3_bin/2,         % +Region, ?SizeBin
            region_area_bin/2,          % +Region, ?AreaBin
            rs_size1_bin/2,             % +RegionSet, ?SizeBin
            rs_size2_bin/2,             % +RegionSet, ?SizeBin
            rs_size3_bin/2,             % +RegionSet, ?SizeBin
            rs_area_bin/2,              % +RegionSet, ?AreaBin
            % thresholds for ALEPH's lazy evaluation
            lteq/2,                     % +X, +Y
            gteq/2,                     % +X, +Y
            % ALEPH types
            size_bin/1,                 % ?Bin
            area_bin/1,                 % ?Bin
            size/1,                     % @Metres
            area/1,                     % @SquareMetres
            count/1,                    % @N
            % statistics
            size_statistics/2           % -RegionsComputed, -SetsComputed
          ]).
:- autoload(library(error), [must_be/2]).
:- use_module(size_native,
              [ size_region_native/3, size_region_bin_native/3,
                size_set_native/3, size_set_bin_native/3,
                size_bin_names_native/2, size_statistics_native/2
              ]).

/** <module> Size: absolute extents and areas of regions and region sets

The paper's features are all scale-free (angles and ratios), so no rule
can tell a coffee mug from a cereal box of the same shape. These
predicates give absolute sizes, computed lazily in C++ on first use and
cached with the scene (cpp/core/size_features.hpp, cpp/foreign/pl_size.cpp):

  - extents d1 >= d2 >= d3: the side lengths of the oriented bounding box
    (report 4.1.4) of a region, or of all the points of a region set
    together (as rs_obb_ratio12/2 uses), in metres, rounded to the
    millimetre;
  - area: of a region, the area of the convex hull of its points projected
    on its plane (the plane of its OBB's two largest axes, as ch_ratio/2
    uses); of a set, the sum of its regions' areas; in m², rounded to
    1e-5 m² (0.1 cm²);
  - rs_regions/2: the number of regions of a set, as n_of_parts/2, but as
    a number of type `count` for lteq/2 and gteq/2.

Two ways to use them in a spec, compared in specs/config6.b:

  - numbers with thresholds found by the learner (ALEPH's lazy evaluation):
    ==
    :- lazy_evaluate(lteq/2).
    :- lazy_evaluate(gteq/2).
    :- modeb(1, rs_size1(+region_set, -size)).
    :- modeb(1, lteq(+size, #size)).
    :- modeb(1, gteq(+size, #size)).
    ==
    The engine leaves the constant open in the bottom clause and picks it,
    when it adds the literal, from the values the covered positives take.
  - bins: `rs_size1_bin(+region_set, #size_bin)`. Length bins in
    centimetres with edges 1, 2, 4, 6, 8, 12, 16, 24, 32, 48, 64:
    `'0-1cm'`, `'1-2cm'`, ..., `'48-64cm'`, `'64cm+'`; area bins with the
    squares of those edges: `'0-1cm2'`, ..., `'4096cm2+'`. A value on an
    edge is in the bin above it.

Errors (as library(plocrl/features)): instantiation_error for an unbound
region, type_error(region, X) for a term that is not `r(Atom, Integer)`,
existence_error(scene, Id), existence_error(region, r(Id, N)); for a set,
type_error(list, S) for a non-list and domain_error(non_empty_list, [])
for []; a set that mixes scenes fails. A bound bin that is not a bin of
its type raises type_error(size_bin, B) / domain_error(size_bin, B)
(area_bin for the area bins); a bin of its type that is not the answer
fails. region_extent/3 and rs_extent/3 raise domain_error(region_size, W)
/ domain_error(set_size, W) for an unknown Which.
*/

		 /*******************************
		 *        SINGLE REGIONS        *
		 *******************************/

%!  region_extent(+Region, +Which, -Value) is det.
%
%   Value is the size Which of Region: `d1`, `d2`, `d3` (OBB side
%   lengths, largest first, metres) or `area` (m²).
%
%   ==
%   ?- region_extent(r(cereal_box_1_1_105, 1), d1, D).
%   ==

region_extent(R, Which, V) :-
    size_region_native(Which, R, V).

%!  region_size1(+Region, -Metres) is det.
%!  region_size2(+Region, -Metres) is det.
%!  region_size3(+Region, -Metres) is det.
%!  region_area(+Region, -SquareMetres) is det.
%
%   The region's OBB extents d1, d2, d3 and its area.

region_size1(R, V) :- size_region_native(d1, R, V).
region_size2(R, V) :- size_region_native(d2, R, V).
region_size3(R, V) :- size_region_native(d3, R, V).
region_area(R, V)  :- size_region_native(area, R, V).

		 /*******************************
		 *          REGION SETS         *
		 *******************************/

%!  rs_extent(+RegionSet, +Which, -Value) is semidet.
%
%   Value is the size Which of the set: `d1`, `d2`, `d3` (the extents of
%   the OBB of all its points, metres), `area` (the sum of its regions'
%   areas, m²) or `count` (its number of regions, as listed). Fails for a
%   set that mixes scenes.

rs_extent(Set, Which, V) :-
    size_set_native(Which, Set, V).

%!  rs_size1(+RegionSet, -Metres) is semidet.
%!  rs_size2(+RegionSet, -Metres) is semidet.
%!  rs_size3(+RegionSet, -Metres) is semidet.
%!  rs_area(+RegionSet, -SquareMetres) is semidet.
%!  rs_regions(+RegionSet, -Count) is semidet.

rs_size1(Set, V)   :- size_set_native(d1, Set, V).
rs_size2(Set, V)   :- size_set_native(d2, Set, V).
rs_size3(Set, V)   :- size_set_native(d3, Set, V).
rs_area(Set, V)    :- size_set_native(area, Set, V).
rs_regions(Set, V) :- size_set_native(count, Set, V).

		 /*******************************
		 *             BINS             *
		 *******************************/

%!  region_size1_bin(+Region, ?Bin) is semidet.
%!  region_size2_bin(+Region, ?Bin) is semidet.
%!  region_size3_bin(+Region, ?Bin) is semidet.
%!  region_area_bin(+Region, ?Bin) is semidet.
%!  rs_size1_bin(+RegionSet, ?Bin) is semidet.
%!  rs_size2_bin(+RegionSet, ?Bin) is semidet.
%!  rs_size3_bin(+RegionSet, ?Bin) is semidet.
%!  rs_area_bin(+RegionSet, ?Bin) is semidet.
%
%   Bin is the size bin (area bin) of the corresponding value, computed
%   from the unrounded value.

region_size1_bin(R, B) :- size_region_bin_native(d1, R, B).
region_size2_bin(R, B) :- size_region_bin_native(d2, R, B).
region_size3_bin(R, B) :- size_region_bin_native(d3, R, B).
region_area_bin(R, B)  :- size_region_bin_native(area, R, B).
rs_size1_bin(S, B)     :- size_set_bin_native(d1, S, B).
rs_size2_bin(S, B)     :- size_set_bin_native(d2, S, B).
rs_size3_bin(S, B)     :- size_set_bin_native(d3, S, B).
rs_area_bin(S, B)      :- size_set_bin_native(area, S, B).

		 /*******************************
		 *          THRESHOLDS          *
		 *******************************/

%!  lteq(+X, +Y) is semidet.
%!  gteq(+X, +Y) is semidet.
%
%   X =< Y, resp. X >= Y, for numbers. Meant for ALEPH's lazy evaluation
%   (`:- lazy_evaluate(lteq/2).`), which binds Y to a threshold taken from
%   the positives' values before calling it.
%
%   @error instantiation_error if X or Y is unbound, type_error(number, T)
%   if one is not a number.

lteq(X, Y) :-
    must_be(number, X),
    must_be(number, Y),
    X =< Y.

gteq(X, Y) :-
    must_be(number, X),
    must_be(number, Y),
    X >= Y.

		 /*******************************
		 *          ALEPH TYPES         *
		 *******************************/

%!  size_bin(?Bin) is nondet.
%!  area_bin(?Bin) is nondet.
%
%   Bin is one of the 12 length bins, resp. area bins, smallest first.

term_expansion(size_bin_facts_, Facts) :-
    size_bin_names_native(Ls, As),
    findall(F, ( member(L, Ls), F = size_bin(L)
               ; member(A, As), F = area_bin(A) ), Facts).

size_bin_facts_.

%!  size(@X) is semidet.
%!  area(@X) is semidet.
%!  count(@X) is semidet.
%
%   Type checks: a non-negative number (a length, an area), resp. a
%   non-negative integer.

size(X)  :- number(X), X >= 0.
area(X)  :- number(X), X >= 0.
count(X) :- integer(X), X >= 0.

%!  size_statistics(-RegionsComputed, -SetsComputed) is det.
%
%   How many region and set sizes were computed since plocrl4pl was
%   loaded, over all scenes (memory cache misses of this module).

size_statistics(R, S) :-
    size_statistics_native(R, S).
