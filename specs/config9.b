% plocrl spec, configuration 9: configuration 6 plus relational structure
% that transfers between objects of a category. Configuration 6's rules
% name absolute centimetre sizes and exact region counts, which hold for
% the two or three training instances of a class; these predicates
% describe a part against its object and how parts meet, which stay the
% same for a larger box:
%   - relative size (library(plocrl/relative_size)): a region's largest
%     OBB extent over its set's, and its hull area over the set's total
%     area, in the bins '0-0.1', '0.1-0.25', '0.25-0.5', '0.5-0.8', '0.8-1';
%   - contact (library(plocrl/adjacency)): adjacent/2, two regions that
%     share a boundary on the grid and are close in depth there;
%     convex/2 and concave/2, adjacent planes whose edge bulges out (a
%     box's outside edge) or folds in (a box on a table, a desk against a
%     wall), judged by their points next to the edge.
% Everything else is configuration 6 (specs/config6.b), which is
% configuration 5 plus the size bins.
%
% Measured against configuration 6, same build, one run each:
%   ./plocrl learn --experiments experiments/ablation.pl \
%       --experiment abl_uw_size --spec SPEC --out DIR --fresh
% (uw-objects, folder split, 10 trials, noise 10, nodes 1000) gave the
% multi-class accuracy (report's measure; true multi-class decision):
%   config6:         86.28 ± 6.11; 85.03 ± 6.39; 10.7 s CPU
%   config9 (this):  87.01 ± 5.44; 84.81 ± 5.94; 11.7 s CPU
% The rules take region_rel_size1_bin/3 and region_rel_area_bin/3 for
% balls and mugs (`member(B, A), region_rel_size1_bin(B, A, '0.5-0.8')`
% beside a size bin); adjacent/2, convex/2 and concave/2 are in every
% bottom clause but in no rule: the size bins already separate the six
% classes' training instances.
:- use_module(library(plocrl)).
:- use_module(library(lists), [member/2]).
:- use_module(library(plocrl/size)).
:- use_module(library(plocrl/relative_size)).
:- use_module(library(plocrl/adjacency)).

% Settings of report section 6 (Parameter Settings in ALEPH).
:- set(clauselength, 10).
:- set(nodes, 10000).
:- set(minpos, 1).

:- modeh(1, class(#class_name, +region_set)).
:- modeb(*, member(-region, +region_set)).
:- modeb(*, n_of_parts(+region_set, #n)).
:- modeb(1, angle(+region, +region, #angle_bin)).
:- modeb(1, normal_spherical_theta(+region, #angle_bin)).
:- modeb(1, normal_spherical_phi(+region, #angle_bin)).
:- modeb(*, ch_ratio(+region, #ratio_bin)).
:- modeb(*, obb_ratio23(+region, #ratio_bin)).
:- modeb(*, obb_ratio13(+region, #ratio_bin)).
:- modeb(*, obb_ratio12(+region, #ratio_bin)).
:- modeb(1, rel_dif_nv_alpha(+region, +region, #angle_bin)).
:- modeb(1, rel_dif_nv_phi(+region, +region, #angle_bin)).
:- modeb(1, rel_dif_nv_theta(+region, +region, #angle_bin)).

:- commutative(angle/3).
:- commutative(rel_dif_nv_alpha/3).

:- determination(class/2, member/2).
:- determination(class/2, n_of_parts/2).
:- determination(class/2, angle/3).
:- determination(class/2, normal_spherical_theta/2).
:- determination(class/2, normal_spherical_phi/2).
:- determination(class/2, ch_ratio/2).
:- determination(class/2, obb_ratio23/2).
:- determination(class/2, obb_ratio13/2).
:- determination(class/2, obb_ratio12/2).
:- determination(class/2, rel_dif_nv_alpha/3).
:- determination(class/2, rel_dif_nv_phi/3).
:- determination(class/2, rel_dif_nv_theta/3).


% Size: the bins of the region set's extents and
% total area, and of each region's largest extent and area.
:- modeb(1, rs_size1_bin(+region_set, #size_bin)).
:- modeb(1, rs_size2_bin(+region_set, #size_bin)).
:- modeb(1, rs_size3_bin(+region_set, #size_bin)).
:- modeb(1, rs_area_bin(+region_set, #area_bin)).
:- modeb(*, region_size1_bin(+region, #size_bin)).
:- modeb(*, region_area_bin(+region, #area_bin)).
:- determination(class/2, rs_size1_bin/2).
:- determination(class/2, rs_size2_bin/2).
:- determination(class/2, rs_size3_bin/2).
:- determination(class/2, rs_area_bin/2).
:- determination(class/2, region_size1_bin/2).
:- determination(class/2, region_area_bin/2).

% Relational structure: a part against its object, and how parts meet.
:- modeb(*, region_rel_size1_bin(+region, +region_set, #rel_bin)).
:- modeb(*, region_rel_area_bin(+region, +region_set, #rel_bin)).
:- modeb(1, adjacent(+region, +region)).
:- modeb(1, convex(+region, +region)).
:- modeb(1, concave(+region, +region)).
:- commutative(adjacent/2).
:- commutative(convex/2).
:- commutative(concave/2).
:- determination(class/2, region_rel_size1_bin/3).
:- determination(class/2, region_rel_area_bin/3).
:- determination(class/2, adjacent/2).
:- determination(class/2, convex/2).
:- determination(class/2, concave/2).

% The class name of the head is a constant taken from the example.
class_name(C) :- atom(C).
% A literal n_of_parts(S, #n) takes its count from the example too.
n(N) :- integer(N), N >= 0.
