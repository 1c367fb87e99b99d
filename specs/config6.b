% plocrl spec, configuration 6 (lever 2): configuration 5 plus
% absolute size. The paper's features are all scale-free (angles, ratios),
% while size is the strongest cue on uw-objects; library(plocrl/size) gives
% the OBB extents d1 >= d2 >= d3 and the hull area of a region and of a
% region set (the OBB of all its points, the sum of its regions' areas),
% here as centimetre bins (edges 1, 2, 4, 6, 8, 12, 16, 24, 32, 48, 64 cm;
% areas the squares of those edges, cm²; see prolog/plocrl/size.pl).
% Everything else is configuration 5 (specs/config5.b): examples
% class(Class, RegionSet), one binary theory per class; the noise setting
% is the experiment's.
%
% Bins or thresholds: chosen by a measured comparison on the embedded data
% in data/ (the cover loop, 3 trials of the folder split, nodes 1000, noise
% 10; not the uw-objects test splits), same build and cache, one run each,
% made when a lazy threshold sat on a training positive's own value (the
% engine now puts it at the margin, aleph/aleph_margin.pl; not measured
% again here):
%   ./plocrl learn --dataset uw_objects_embedded --spec SPEC --trials 3 \
%                  --noise 10 --nodes 1000 --out DIR --fresh
% gave, per trial, the multi-class accuracy (sum of TP over the test
% positives), and over the 3 trials the pooled precision TP/(TP+FP), the
% rules per trial and the process CPU time:
%   config5 (no size):                71.01, 51.43, 68.12 (mean 63.5); 48.2%; 68 rules; 60 s
%   bins (this file):                 82.61, 74.29, 91.30 (mean 82.7); 84.3%; 20 rules; 23 s
%   lazy lteq/gteq (config6_lazy.b):  59.42, 42.86, 71.01 (mean 57.8); 50.6%; 35 rules; 51 s
% so the bins are used. Such a threshold was a value of a training positive,
% the extreme one that excludes the negatives (`rs_size2(A, B), lteq(B,
% 0.264), gteq(B, 0.209)` for water_bottle), so it hugs the two or three
% training PDIS of a class and misses test objects a few millimetres
% outside; a bin has a margin of its own (steps of about 1.5x) and reads as
% plainly: `class(water_bottle, A) :- rs_size1_bin(A, '32-48cm').`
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


% Size (lever 2): the bins of the region set's extents and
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

% The class name of the head is a constant taken from the example.
class_name(C) :- atom(C).
% A literal n_of_parts(S, #n) takes its count from the example too.
n(N) :- integer(N), N >= 0.
