% plocrl spec for the multi-class tree (learner(tree)), configuration 5's
% predicates only: the paper's relational and scale-free tests with their
% bins (specs/config5.b). The tree learns from the examples of all
% classes at once; a test's constant is one the examples take.
:- use_module(library(plocrl)).
:- use_module(library(lists), [member/2]).

:- modeh(1, class(#class_name, +region_set)).
:- modeb(*, member(-region, +region_set)).
:- modeb(1, angle(+region, +region, #angle_bin)).
:- modeb(1, normal_spherical_theta(+region, #angle_bin)).
:- modeb(1, normal_spherical_phi(+region, #angle_bin)).
:- modeb(1, ch_ratio(+region, #ratio_bin)).
:- modeb(1, obb_ratio23(+region, #ratio_bin)).
:- modeb(1, obb_ratio13(+region, #ratio_bin)).
:- modeb(1, obb_ratio12(+region, #ratio_bin)).
:- modeb(1, rel_dif_nv_alpha(+region, +region, #angle_bin)).
:- modeb(1, rel_dif_nv_phi(+region, +region, #angle_bin)).
:- modeb(1, rel_dif_nv_theta(+region, +region, #angle_bin)).

:- determination(class/2, member/2).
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

class_name(C) :- atom(C).
