:- module(plocrl_relative_size,
          [ region_rel_size1/3,         % +Region, +RegionSet, -Ratio
            region_rel_area/3,          % +Region, +RegionSet, -Ratio
            rs_rel_size2/2,             % +RegionSet, -Ratio
            rs_rel_size3/2,             % +RegionSet, -Ratio
            region_rel_size1_bin/3,     % +Region, +RegionSet, ?RelBin
            region_rel_area_bin/3,      % +Region, +RegionSet, ?RelBin
            rel_bin/1,                  % ?RelBin
            fraction/1                  % @Ratio
          ]).
:- autoload(library(error), [domain_error/2, type_error/2]).
:- autoload(library(lists), [nth0/3]).
:- use_module(size, [region_size1/2, region_area/2, rs_size1/2, rs_size2/2,
                     rs_size3/2, rs_area/2]).

/** <module> Relative size: a part against the whole object

library(plocrl/size) measures in centimetres, so a rule learned on two
cereal boxes names their sizes and misses a third, larger box. These
predicates give a part's size as a fraction of its region set's, which
stays the same for a box twice as large:

  - region_rel_size1/3: the region's largest OBB extent (region_size1/2)
    over the set's (rs_size1/2);
  - region_rel_area/3: the region's hull area (region_area/2) over the
    set's total area (rs_area/2, the sum of its regions' areas).

The object's own proportions, which stay the same for a taller or
smaller object of the same shape:

  - rs_rel_size2/2: the set's middle OBB extent over its largest
    (rs_size2/2 over rs_size1/2): near 1 for a squat box or a ball, near
    0.4 for a bottle;
  - rs_rel_size3/2: its smallest extent over its largest (rs_size3/2 over
    rs_size1/2): how deep the seen surface is against its length.

All are in [0, 1], rounded to 0.001; a part's is capped at 1, as a
region's box, along its own axes, can be a little longer than the set's
longest side. A set of zero extent or area gives 1. The same proportions,
inverted and binned, are rs_obb_ratio12/2 ... in library(plocrl/features);
these raw fractions suit the thresholds of the tree learner.

Bins (rel_bin/1), roughly doubling, for the questions a rule asks of a
part (a sliver, a quarter, half of it, most of it, all of it): `'0-0.1'`,
`'0.1-0.25'`, `'0.25-0.5'`, `'0.5-0.8'`, `'0.8-1'`; a value on an edge is in
the bin above it. The raw ratios, of type `fraction`, also suit the
lazily evaluated lteq/2 and gteq/2 of library(plocrl/size).

Built on library(plocrl/size)'s raw values and its cache (no foreign
code of its own): a call is two cached size lookups and a division.

Errors: as library(plocrl/size) for the region and the set;
domain_error(region_of_set(Set), Region) for a Region that is not in Set;
type_error(rel_bin, B) / domain_error(rel_bin, B) for a bound bin that is
not one. A set that mixes scenes fails.
*/

%!  region_rel_size1(+Region, +RegionSet, -Ratio) is semidet.
%
%   Ratio is Region's largest OBB extent over RegionSet's.
%
%   ==
%   ?- segment(cereal_box_1_1_105, Rs), member(R, Rs),
%      region_rel_size1(R, Rs, F).
%   ==

region_rel_size1(R, Set, F) :-
    region_size1(R, D),
    rs_size1(Set, Whole),
    in_set(R, Set),
    fraction_of(D, Whole, F).

%!  region_rel_area(+Region, +RegionSet, -Ratio) is semidet.
%
%   Ratio is Region's hull area over RegionSet's total area.

region_rel_area(R, Set, F) :-
    region_area(R, A),
    rs_area(Set, Whole),
    in_set(R, Set),
    fraction_of(A, Whole, F).

%!  rs_rel_size2(+RegionSet, -Ratio) is semidet.
%!  rs_rel_size3(+RegionSet, -Ratio) is semidet.
%
%   Ratio is RegionSet's middle (resp. smallest) OBB extent over its
%   largest, the extents of rs_size2/2 (rs_size3/2) and rs_size1/2.
%
%   ==
%   ?- segment(spray_1_1_1, Rs), rs_rel_size2(Rs, F).
%   ==

rs_rel_size2(Set, F) :-
    rs_size2(Set, D),
    rs_size1(Set, Whole),
    fraction_of(D, Whole, F).

rs_rel_size3(Set, F) :-
    rs_size3(Set, D),
    rs_size1(Set, Whole),
    fraction_of(D, Whole, F).

%!  region_rel_size1_bin(+Region, +RegionSet, ?Bin) is semidet.
%!  region_rel_area_bin(+Region, +RegionSet, ?Bin) is semidet.
%
%   Bin is the rel_bin/1 of region_rel_size1/3, resp. region_rel_area/3.

region_rel_size1_bin(R, Set, Bin) :-
    check_rel_bin(Bin),
    region_rel_size1(R, Set, F),
    rel_bin_of(F, Bin0),
    Bin = Bin0.

region_rel_area_bin(R, Set, Bin) :-
    check_rel_bin(Bin),
    region_rel_area(R, Set, F),
    rel_bin_of(F, Bin0),
    Bin = Bin0.

%!  rel_bin(?Bin) is nondet.
%
%   Bin is one of the five fraction bins, smallest first (an ALEPH type).

rel_bin('0-0.1').
rel_bin('0.1-0.25').
rel_bin('0.25-0.5').
rel_bin('0.5-0.8').
rel_bin('0.8-1').

%!  fraction(@X) is semidet.
%
%   Type check: a number in [0, 1].

fraction(X) :- number(X), X >= 0, X =< 1.

		 /*******************************
		 *            HELPERS           *
		 *******************************/

in_set(R, Set) :-
    (   memberchk(R, Set)
    ->  true
    ;   domain_error(region_of_set(Set), R)
    ).

fraction_of(Part, Whole, F) :-
    (   Whole > 0
    ->  F is min(1.0, round(Part / Whole * 1000) / 1000.0)
    ;   F = 1.0
    ).

rel_bin_of(F, Bin) :-
    rel_edges(Es),
    count_below(Es, F, 0, K),
    nth0(K, ['0-0.1', '0.1-0.25', '0.25-0.5', '0.5-0.8', '0.8-1'], Bin).

rel_edges([0.1, 0.25, 0.5, 0.8]).

count_below([], _, K, K).
count_below([E|Es], F, K0, K) :-
    (   F >= E
    ->  K1 is K0 + 1,
        count_below(Es, F, K1, K)
    ;   K = K0
    ).

check_rel_bin(Bin) :-
    (   var(Bin)
    ->  true
    ;   \+ atom(Bin)
    ->  type_error(rel_bin, Bin)
    ;   rel_bin(Bin)
    ->  true
    ;   domain_error(rel_bin, Bin)
    ).

%@ ?- scene_open('data/uw-objects/cereal_box/cereal_box_1/cereal_box_1_1_105_depthcrop.png',
%@               _, [min_region_base(10)]),
%@    segment(cereal_box_1_1_105, Rs), R = r(cereal_box_1_1_105, 8),
%@    region_rel_size1(R, Rs, F), region_rel_area_bin(R, Rs, B).
%@ F = 0.54, B = '0.5-0.8'.
