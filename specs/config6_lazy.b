% plocrl spec: configuration 6 with lazy thresholds instead of bins (the
% ablation's lever 2), kept for the comparison written in specs/config6.b, which uses
% the bins. Configuration 5 plus the raw sizes of library(plocrl/size)
% (metres, m², rounded to the millimetre, resp. 0.1 cm²) and lteq/2,
% gteq/2 declared lazy: the engine leaves the threshold open in the bottom
% clause and takes it from the covered positives' values when it adds the
% literal (aleph/aleph_lazy.pl).
:- use_module(library(plocrl)).
:- use_module(library(lists), [member/2]).
:- use_module(library(plocrl/size)).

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


% Size (lever 2): absolute extents and areas, library(plocrl/size).
:- lazy_evaluate(lteq/2).
:- lazy_evaluate(gteq/2).
:- modeb(1, rs_size1(+region_set, -size)).
:- modeb(1, rs_size2(+region_set, -size)).
:- modeb(1, rs_size3(+region_set, -size)).
:- modeb(1, rs_area(+region_set, -area)).
:- modeb(1, region_size1(+region, -size)).
:- modeb(1, region_area(+region, -area)).
:- modeb(1, lteq(+size, #size)).
:- modeb(1, gteq(+size, #size)).
:- modeb(1, lteq(+area, #area)).
:- modeb(1, gteq(+area, #area)).
:- determination(class/2, rs_size1/2).
:- determination(class/2, rs_size2/2).
:- determination(class/2, rs_size3/2).
:- determination(class/2, rs_area/2).
:- determination(class/2, region_size1/2).
:- determination(class/2, region_area/2).
:- determination(class/2, lteq/2).
:- determination(class/2, gteq/2).

% The class name of the head is a constant taken from the example.
class_name(C) :- atom(C).
% A literal n_of_parts(S, #n) takes its count from the example too.
n(N) :- integer(N), N >= 0.
