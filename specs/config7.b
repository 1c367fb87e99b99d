% plocrl spec, configuration 7 (lever 3): configuration 5 plus the
% curved primitives of library(plocrl/curved). The planar segmentation cuts
% balls, mugs, bottles and spray cans into narrow strips that are planar
% within the sensor noise; library(plocrl/curved) fits spheres and
% cylinders (least squares) to the frame's smooth components and says which
% regions lie on them (cpp/core/curved_surfaces.hpp, curved_fit.hpp):
%   cylinder(R), sphere(R)       R lies on a fitted cylinder / sphere
%   radius(R, Bin)               its radius, bins '1-2 cm' ... '10-25 cm'
%   axis_angle(C, P, Bin)        cylinder axis against region P's normal,
%                                the paper's angle bins
%   rs_has_cylinder(S), rs_has_sphere(S)   some region of S does
% Measured with the cover loop on the embedded data in data/ (3 trials of
% the folder split, nodes 1000, noise 10; not the uw-objects test splits),
% same build and cache, one run each:
%   ./plocrl learn --dataset uw_objects_embedded --spec SPEC --trials 3 \
%                  --noise 10 --nodes 1000 --out DIR --fresh
%   config5: multi-class accuracy per trial 71.01, 51.43, 68.12 (mean 63.5),
%            binary accuracy 82.5, 11.3 rules per theory
%   config7: 72.46, 64.29, 81.16 (mean 72.6), binary 85.1, 8.0 rules;
%            recall ball 47 -> 89, water_bottle 41 -> 60, trash_box 58 -> 60,
%            coffee_mug 92 -> 89, spray 47 -> 44, cereal_box 92 = 92;
%            e.g. class(ball, A) :- member(B, A), sphere(B), radius(B, '3-4 cm').
% Everything else is configuration 5 (specs/config5.b): examples
% class(Class, RegionSet), one binary theory per class; the noise setting
% is the experiment's.
:- use_module(library(plocrl)).
:- use_module(library(lists), [member/2]).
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
% the curved primitives (lever 3)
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
