% plocrl spec: configuration 5 (specs/config5.b, report Figure 7.1) plus the
% support and background marks of library(plocrl/support) (lever 1,
% the "mark" variant): the region sets keep the table and wall regions, and
% rules can say which regions are the object's, which is the support, and
% how a region stands to the support (touching it, its height above it, the
% angle of its face to the support's up). Everything else as config5.b.
% Examples are class(Class, RegionSet) (report section 5, second form);
% one binary theory is learned per class, its negatives being the other
% classes' region sets renamed to class(Class, RegionSet). See specs/README.md.
% The noise setting is the experiment's (Figure 7.1 used :- set(noise, 10)).

% The feature predicates (computed lazily on regions r(SceneId, N)) and
% the types angle_bin/1, ratio_bin/1, axis/1, direction/1, region_set/1.
:- use_module(library(plocrl)).
:- use_module(library(plocrl/support)).
:- use_module(library(lists), [member/2]).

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

:- modeb(*, object_region(+region)).
:- modeb(*, support(+region)).
:- modeb(*, background(+region)).
:- modeb(*, on_support(+region)).
:- modeb(1, height_above_support(+region, #height_bin)).
:- modeb(1, angle_to_support(+region, #angle_bin)).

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
:- determination(class/2, object_region/1).
:- determination(class/2, support/1).
:- determination(class/2, background/1).
:- determination(class/2, on_support/1).
:- determination(class/2, height_above_support/2).
:- determination(class/2, angle_to_support/2).

% The class name of the head is a constant taken from the example.
class_name(C) :- atom(C).
% A literal n_of_parts(S, #n) takes its count from the example too.
n(N) :- integer(N), N >= 0.
