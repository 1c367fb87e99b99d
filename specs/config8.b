% plocrl spec, configuration 8 (all levers together): configuration
% 5 (specs/config5.b, report Figure 7.1) plus
%   - the support and background marks of library(plocrl/support)
%     (specs/config5_support.b, lever 1's "mark" variant),
%   - the size bins of library(plocrl/size) (specs/config6.b, lever 2),
%   - the curved primitives of library(plocrl/curved) (specs/config7.b,
%     lever 3),
% each declared exactly as in its own spec, so a rule here can use any of
% them. Examples class(Class, RegionSet), one binary theory per class; the
% noise setting is the experiment's. The ablation (experiments/ablation.pl)
% runs it with background(drop) and settings validated on the training
% split.

:- use_module(library(plocrl)).
:- use_module(library(lists), [member/2]).
:- use_module(library(plocrl/support)).
:- use_module(library(plocrl/size)).
:- use_module(library(plocrl/curved)).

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

% support and background marks (lever 1)
:- modeb(*, object_region(+region)).
:- modeb(*, support(+region)).
:- modeb(*, background(+region)).
:- modeb(*, on_support(+region)).
:- modeb(1, height_above_support(+region, #height_bin)).
:- modeb(1, angle_to_support(+region, #angle_bin)).

% size (lever 2)
:- modeb(1, rs_size1_bin(+region_set, #size_bin)).
:- modeb(1, rs_size2_bin(+region_set, #size_bin)).
:- modeb(1, rs_size3_bin(+region_set, #size_bin)).
:- modeb(1, rs_area_bin(+region_set, #area_bin)).
:- modeb(*, region_size1_bin(+region, #size_bin)).
:- modeb(*, region_area_bin(+region, #area_bin)).

% curved primitives (lever 3)
:- modeb(1, cylinder(+region)).
:- modeb(1, sphere(+region)).
:- modeb(1, radius(+region, #radius_bin)).
:- modeb(1, axis_angle(+region, +region, #angle_bin)).
:- modeb(1, rs_has_cylinder(+region_set)).
:- modeb(1, rs_has_sphere(+region_set)).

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
:- determination(class/2, rs_size1_bin/2).
:- determination(class/2, rs_size2_bin/2).
:- determination(class/2, rs_size3_bin/2).
:- determination(class/2, rs_area_bin/2).
:- determination(class/2, region_size1_bin/2).
:- determination(class/2, region_area_bin/2).
:- determination(class/2, cylinder/1).
:- determination(class/2, sphere/1).
:- determination(class/2, radius/2).
:- determination(class/2, axis_angle/3).
:- determination(class/2, rs_has_cylinder/1).
:- determination(class/2, rs_has_sphere/1).

% The class name of the head is a constant taken from the example.
class_name(C) :- atom(C).
% A literal n_of_parts(S, #n) takes its count from the example too.
n(N) :- integer(N), N >= 0.
