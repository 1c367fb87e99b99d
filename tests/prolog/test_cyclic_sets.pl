/*  A cyclic list handed as a region set is a type error, not an endless
    walk or a crash of the process (the foreign walks of region sets check
    for a cycle), for every set predicate of the libraries. Real crop:
    ball_1_1_10 of ../shared/data/uw-objects.
*/
:- module(test_cyclic_sets, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/size)).
:- use_module(library(plocrl/curved)).
:- use_module(library(plocrl/relative_size)).

cyclic_set(L) :-
    getenv('PLOCRL_SHARED', Shared),
    atom_concat(Shared, '/data/uw-objects/ball/ball_1/ball_1_1_10_depthcrop.png', F),
    scene_open(F, S, [camera(kinect), min_region_base(10), id(cyclic_ball_1_1_10)]),
    segment(S, [R|_]),
    L = [R|L].

% Name-Goal, the set put in later (plunit keeps a test's bindings, and a
% cyclic term cannot be kept)
set_goal(rs_size1, L, rs_size1(L, _)).
set_goal(rs_area, L, rs_area(L, _)).
set_goal(rs_size1_bin, L, rs_size1_bin(L, _)).
set_goal(rs_obb_ratio12, L, rs_obb_ratio12(L, _)).
set_goal(n_of_parts, L, n_of_parts(L, _)).
set_goal(rs_has_sphere, L, rs_has_sphere(L)).
set_goal(rs_has_cylinder, L, rs_has_cylinder(L)).
set_goal(region_rel_size1, L, region_rel_size1(r(cyclic_ball_1_1_10, 1), L, _)).

:- begin_tests(cyclic_region_sets).

test(type_error, [forall(set_goal(Name, _, _))]) :-
    cyclic_set(L),
    set_goal(Name, L, G),
    catch(call_with_time_limit(10, G), E, true),
    (   nonvar(E), E = error(type_error(list, _), _) -> Ok = true ; Ok = false ),
    assertion(Name-Ok == Name-true).

:- end_tests(cyclic_region_sets).
