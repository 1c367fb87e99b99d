/*  The element join (aleph/aleph_join.pl): a goal group of member/2
    literals and tests proved over bitsets of list positions must give
    the cover the Prolog proof of the group gives, on every example: on
    a hand-made problem with known answers, and on real region sets
    (uw-objects crops, configuration 5 features) for unary, binary,
    reversed, same-variable and three-variable groups; a group that does
    not fit is left to Prolog; a plan is kept across the problems of one
    background; with `element_join` false the engine takes the old path
    and learns the same theory.

    swipl -p library=prolog -p library=aleph -p foreign=BUILD/lib \
          -g "load_test_files([])" -g run_tests -t halt tests/prolog/test_aleph_join.pl
*/
:- module(test_aleph_join, []).
:- use_module(library(plunit)).
:- use_module(library(plocrl)).
:- use_module(library(aleph)).
:- use_module(library(aleph_join)).
:- use_module(library(aleph_group_cache), [with_group_cache/2]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(plocrl/support).
:- use_module(library(lists)).
:- use_module(library(filesex), [directory_file_path/3,
                                 delete_directory_and_contents/1]).

:- initialization(use_temp_cache(_)).

		 /*******************************
		 *   A TINY PROBLEM, BY HAND    *
		 *******************************/

%   Elements a..e; red/1, left/2 a chain a-b-c-d plus the loop e-e;
%   boom/1 raises on d (a background error counts as failure); spin/1
%   holds of a and never ends on anything else; odd/2 raises when its
%   first argument is a and holds of (b, b); blue/1 holds of b.
tiny_background(
"% tiny element-join problem (written by test_aleph_join.pl)
:- modeh(1, p(+set)).
:- modeb(*, member(-elem, +set)).
:- modeb(1, red(+elem)).
:- modeb(1, left(+elem, +elem)).
:- determination(p/1, member/2).
:- determination(p/1, red/1).
:- determination(p/1, left/2).
red(a). red(c).
left(a, b). left(b, c). left(c, d). left(e, e).
boom(X) :- X == d, !, throw(error(boom, _)).
boom(X) :- X == a.
next(a, b).
spin(X) :- X == a, !.
spin(X) :- spin(X).
odd(X, _) :- X == a, !, throw(error(odd, _)).
odd(b, b).
blue(b).
").

tiny_examples([ p([a,b,c]), p([b,d]), p([d]), p([]), p([c,a]),
                p([a,b,d]), p([e]), p([d,c,b,a]) ]).

:- dynamic tiny_stem_/1.

tiny_stem(Stem) :-
    (   tiny_stem_(Stem) -> true
    ;   tmp_file(aleph_join, Dir), make_directory(Dir),
        at_halt(catch(delete_directory_and_contents(Dir), _, true)),
        directory_file_path(Dir, tiny, Stem),
        tiny_background(B), tiny_examples(Es),
        file_name_extension(Stem, b, BF),
        setup_call_cleanup(open(BF, write, S), write(S, B), close(S)),
        file_name_extension(Stem, f, FF),
        setup_call_cleanup(open(FF, write, P),
                           forall(member(E, Es), format(P, '~q.~n', [E])),
                           close(P)),
        file_name_extension(Stem, n, NF),
        setup_call_cleanup(open(NF, write, N), true, close(N)),
        assertz(tiny_stem_(Stem))
    ).

%   join_cover(+Head, +Goals, -Cover): per positive example, in order,
%   the join's result (true, false or fallback); fails when the group
%   does not fit.
join_cover(H, Gs0, Cover) :-
    aleph_state:problem_module(M),
    maplist(qualify(M), Gs0, Gs),
    with_group_cache(fresh,
        ( aleph_group_cache:group_cache(XC),
          arg(7, XC, Store),
          join_plan(M, H, Gs, Store, Plan),
          aleph_group_cache:example_xids(XC, pos, XIds),
          aleph_state:examples_array(pos, Arr),
          functor(Arr, _, N),
          findall(R, ( between(1, N, I), arg(I, Arr, E), arg(I, XIds, XI),
                       join_proves(Plan, 200000, E, XI, R) ), Cover) )).

%   The Prolog proof of the group on each positive example.
prolog_cover(H, Gs0, Cover) :-
    aleph_state:problem_module(M),
    maplist(qualify(M), Gs0, Gs),
    aleph_state:examples_array(pos, Arr),
    functor(Arr, _, N),
    findall(R, ( between(1, N, I), arg(I, Arr, E),
                 (   \+ \+ ( H = E, catch(prove_all(Gs), _, fail) )
                 ->  R = true ; R = false ) ), Cover).

qualify(M, G, M:G).

prove_all([]).
prove_all([G|Gs]) :- call(G), prove_all(Gs).

tiny_group(unary,     p(S), [member(X, S), red(X)],
           [true, false, false, false, true, true, false, true]).
tiny_group(binary,    p(S), [member(X, S), member(Y, S), left(X, Y)],
           [true, false, false, false, false, true, true, true]).
tiny_group(reversed,  p(S), [member(X, S), member(Y, S), left(Y, X), red(Y)],
           [true, false, false, false, false, true, false, true]).
tiny_group(same_var,  p(S), [member(X, S), left(X, X)],
           [false, false, false, false, false, false, true, false]).
tiny_group(twice,     p(S), [member(X, S), member(Y, S), left(X, Y), left(Y, X)],
           [false, false, false, false, false, false, true, false]).
tiny_group(three,     p(S), [member(X, S), member(Y, S), left(X, Y),
                             member(Z, S), left(Y, Z)],
           [true, false, false, false, false, false, true, true]).
tiny_group(three_red, p(S), [member(X, S), red(X), member(Y, S), left(X, Y),
                             member(Z, S), left(Y, Z), red(Z)],
           [true, false, false, false, false, false, false, true]).

:- begin_tests(aleph_join_tiny, [setup((tiny_stem(S), with_output_to(string(_), read_all(S))))]).

test(known_answers, [forall(tiny_group(Name, H, Gs, Expected))]) :-
    join_cover(H, Gs, Join),
    prolog_cover(H, Gs, Prolog),
    assertion(Name-Join == Name-Expected),
    assertion(Name-Prolog == Name-Expected).

% An output variable (next/2 binds Y) or a test of the head's variable
% alone: the group does not fit.
test(not_fitting) :-
    assertion(\+ join_cover(p(S), [member(X, S), next(X, _)], _)),
    assertion(\+ join_cover(p(S), [member(X, S), length(S, 2), red(X)], _)),
    assertion(\+ join_cover(p(S), [member(X, S), member(_, X)], _)).

% boom/1 raises on d: the join makes its table by calling boom/1 on
% every element, so it leaves the examples holding d to the Prolog proof
% (fallback), and decides the others as Prolog does.
test(error_falls_back) :-
    join_cover(p(S), [member(X, S), boom(X)], Join),
    prolog_cover(p(S), [member(X, S), boom(X)], Prolog),
    assertion(Prolog == [true, false, false, false, true, true, false, false]),
    assertion(Join == [true, fallback, fallback, false, true, fallback, false, fallback]).

% spin/1 never ends on b..e: each line that calls it there passes
% proof_inferences, and the example goes to the (bounded) Prolog proof,
% which stops at a's solution before it reaches the others. The join
% itself ends; the empty list needs no call.
test(endless_test_falls_back) :-
    join_cover(p(S), [member(X, S), spin(X)], Join),
    assertion(Join == [fallback, fallback, fallback, false, fallback, fallback,
                       fallback, fallback]).

% The one documented difference besides the inference bound: choosing
% X from blue/1's table ({b}) first, the join never calls odd(a, _),
% which raises; the Prolog proof tries X = a first where a comes before b
% and fails on the error.
test(error_never_met_by_the_join) :-
    Gs = [member(X, S), member(Y, S), odd(X, Y), blue(X)],
    join_cover(p(S), Gs, Join),
    prolog_cover(p(S), Gs, Prolog),
    assertion(Join == [true, true, false, false, false, true, false, true]),
    assertion(Prolog == [false, true, false, false, false, false, false, true]).

% Groups proved one after the other in one cache share the tables of
% red/1 and left/2: the same answers as each alone.
test(tables_shared) :-
    Groups = [unary, binary, reversed, three_red, unary],
    aleph_state:problem_module(M),
    with_group_cache(fresh,
        ( aleph_group_cache:group_cache(XC), arg(7, XC, Store),
          aleph_group_cache:example_xids(XC, pos, XIds),
          aleph_state:examples_array(pos, Arr),
          functor(Arr, _, N),
          forall(member(Name, Groups),
                 ( tiny_group(Name, H, Gs, Expected),
                   maplist(qualify(M), Gs, QGs),
                   join_plan(M, H, QGs, Store, Plan),
                   findall(R, ( between(1, N, I), arg(I, Arr, E), arg(I, XIds, XI),
                                join_proves(Plan, 200000, E, XI, R) ), Cover),
                   assertion(Name-Cover == Name-Expected) )) )).

% A second proof of the same group on the same example makes no table.
test(tables_reused) :-
    H = p(S), Gs = [member(X, S), member(Y, S), left(X, Y), red(Y)],
    aleph_state:problem_module(M),
    maplist(qualify(M), Gs, QGs),
    with_group_cache(fresh,
        ( aleph_group_cache:group_cache(XC), arg(7, XC, Store),
          join_plan(M, H, QGs, Store, Plan),
          aleph_group_cache:example_xids(XC, pos, XIds),
          aleph_state:examples_array(pos, Arr),
          arg(1, Arr, E), arg(1, XIds, XI),
          join_stats(join(_, _, T0, L0)),
          join_proves(Plan, 200000, E, XI, R1),
          join_stats(join(_, _, T1, L1)),
          join_proves(Plan, 200000, E, XI, R2),
          join_stats(join(_, _, T2, L2)) )),
    assertion(R1 == true),            % p([a,b,c]): left(b, c), c red
    assertion(R2 == true),
    assertion(T1 =:= T0 + 2),         % red/1 and left/2 on this example
    assertion(L1 > L0),
    assertion(T2 =:= T1),
    assertion(L2 =:= L1).

% A plan is made once per head and group in the group cache's life, and
% kept without the problem module: the same problem read again (a new
% module, the same background) gets the kept plan, qualified with the
% new module, and the same answers.
test(plans_kept_across_problems) :-
    tiny_stem(Stem),
    tiny_group(three_red, H, Gs, Expected),
    plan_in_problem(Stem, H, Gs, M1, P1, Cover1, N1),
    plan_in_problem(Stem, H, Gs, M2, P2, Cover2, N2),
    assertion(M1 \== M2),
    assertion(Cover1 == Expected),
    assertion(Cover2 == Expected),
    assertion(N2 =:= N1),               % no plan made for the second
    assertion(mentions(P1, M1)),
    assertion(\+ mentions(P2, M1)),
    assertion(mentions(P2, M2)).

:- end_tests(aleph_join_tiny).

mentions(T, A) :- sub_term(S, T), S == A, !.

%   Reads the problem Stem, then, in the thread's group cache (shared by
%   the problems of one background), the plan of H :- Gs in its module M,
%   the join's cover of the positives and the plans kept.
plan_in_problem(Stem, H, Gs0, M, Plan, Cover, Kept) :-
    with_output_to(string(_), read_all(Stem)),
    aleph_state:problem_module(M),
    maplist(qualify(M), Gs0, Gs),
    with_group_cache(shared,
        ( aleph_group_cache:group_cache(XC), arg(7, XC, Store),
          plan(M, H, Gs, Store, Plan),
          arg(5, Store, Plans), trie_property(Plans, value_count(Kept)),
          aleph_group_cache:example_xids(XC, pos, XIds),
          aleph_state:examples_array(pos, Arr),
          functor(Arr, _, N),
          findall(R, ( between(1, N, I), arg(I, Arr, E), arg(I, XIds, XI),
                       join_proves(Plan, 200000, E, XI, R) ), Cover) )).


		 /*******************************
		 *      REAL REGION SETS        *
		 *******************************/

%   ball.b (config5), .f, .n: every 20th crop of ball against cereal_box
%   and coffee_mug.
real_stem(Stem) :- ball_problem(20, aleph_join_real, Stem).

%   The covers of the join and of the Prolog proof on both example sets.
covers_both(H, Gs0, Join, Prolog) :-
    aleph_state:problem_module(M),
    maplist(qualify(M), Gs0, Gs),
    with_group_cache(fresh,
        ( aleph_group_cache:group_cache(XC), arg(7, XC, Store),
          join_plan(M, H, Gs, Store, Plan),
          findall(T-R, ( member(T, [pos, neg]),
                         aleph_group_cache:example_xids(XC, T, XIds),
                         aleph_state:examples_array(T, Arr),
                         functor(Arr, _, N), between(1, N, I),
                         arg(I, Arr, E), arg(I, XIds, XI),
                         join_proves(Plan, 200000, E, XI, R) ), Join) )),
    findall(T-R, ( member(T, [pos, neg]),
                   aleph_state:examples_array(T, Arr),
                   functor(Arr, _, N), between(1, N, I), arg(I, Arr, E),
                   (   \+ \+ ( H = E, catch(prove_all(Gs), _, fail) )
                   ->  R = true ; R = false ) ), Prolog).

real_group(unary, [member(A, S), normal_spherical_theta(A, '-90 ± 15')], S).
real_group(unary_two, [member(A, S), ch_ratio(A, '1.0 ± 0.25'),
                       obb_ratio13(A, '7.0 ± 0.25')], S).
real_group(binary, [member(A, S), member(B, S), angle(A, B, '135 ± 15')], S).
real_group(reversed, [member(A, S), member(B, S), rel_dif_nv_phi(B, A, '90 ± 15'),
                      normal_spherical_theta(A, '-90 ± 15')], S).
% angle/3 of a region with itself holds for no bin on these sets
real_group(same_var, [member(A, S), angle(A, A, '0 ± 15')], S).
real_group(both_ways, [member(A, S), member(B, S), rel_dif_nv_theta(A, B, '0 ± 15'),
                       rel_dif_nv_theta(B, A, '0 ± 15')], S).
real_group(three, [member(C, S), member(D, S), angle(D, C, '0 ± 15'),
                   member(E, S), angle(E, C, '90 ± 15'), angle(E, D, '90 ± 15')], S).
real_group(three_wide, [member(C, S), normal_spherical_theta(C, '-90 ± 15'),
                        member(D, S), member(E, S), angle(E, C, '90 ± 15'),
                        rel_dif_nv_alpha(D, E, '0 ± 15')], S).

:- begin_tests(aleph_join_real, [setup((real_stem(S), with_output_to(string(_), read_all(S))))]).

test(same_cover, [forall(real_group(Name, Gs, S))]) :-
    covers_both(class(ball, S), Gs, Join, Prolog),
    length(Prolog, N),
    assertion(N > 30),
    assertion(Name-Join == Name-Prolog).

% The groups above are not trivial: each side has examples covered and
% examples not covered by some of them.
test(groups_discriminate) :-
    findall(Name-T-F, ( real_group(Name, Gs, S),
                        covers_both(class(ball, S), Gs, _, P),
                        aggregate_all(count, member(_-true, P), T),
                        aggregate_all(count, member(_-false, P), F) ), Counts),
    assertion(( member(binary-T1-F1, Counts), T1 > 0, F1 > 0 )),
    assertion(( member(three-T2-F2, Counts), T2 > 0, F2 > 0 )),
    assertion(( member(unary-T3-F3, Counts), T3 > 0, F3 > 0 )).

% An output variable or a test of the head's variable alone: not fitting,
% such groups keep the compiled-clause proof.
test(not_fitting) :-
    assertion(\+ covers_both(class(ball, S), [member(A, S), member(B, S), angle(A, B, _)], _, _)),
    assertion(\+ covers_both(class(ball, S), [n_of_parts(S, 10)], _, _)).

% The engine with the join and without it (the compiled clauses): the
% same theory and clause count; the join proves groups only when on.
test(setting_off_is_old_path) :-
    real_stem(Stem),
    learn(Stem, [element_join=false], T0, N0, P0),
    learn(Stem, [element_join=true], T1, N1, P1),
    assertion(T0 \== []),
    assertion(N0 == N1),
    assertion(maplist([X, Y]>>(X =@= Y), T0, T1)),
    assertion(P0 =:= 0),
    assertion(P1 > 1000).

:- end_tests(aleph_join_real).

%   Learns, giving the theory, the clauses counted and the join's proofs.
learn(Stem, Settings, Theory, Clauses, Proofs) :-
    join_stats(join(J0, F0, _, _)),
    with_output_to(string(_), ( read_all(Stem),
                                aleph_induce([verbose=0, noise=2|Settings], Theory) )),
    join_stats(join(J1, F1, _, _)),
    aleph_state:clauses_constructed(Clauses),
    Proofs is (J1 - J0) + (F1 - F0).
