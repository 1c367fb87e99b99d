/*  The searches ar, ic, id, ils, rls (gsat, wsat, rrr, anneal), scs and
    false (aleph_search_strategies.pl), each on a problem written here
    with a known answer: tests/prolog/aleph/planted (the good objects
    are the red big ones), trains and the manual's constraint example
    (tests/prolog/aleph/constraints).
*/
:- module(test_aleph_strategies, []).
:- use_module(library(plunit)).
:- use_module(library(aleph)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aleph_search_strategies), [association_rules/1, constraint_search/1,
                                                 scs_sample_size/1]).

:- use_module(aleph_fixtures, [read_fixture/1]).

learn(Problem, Settings, Theory) :-
    read_fixture(Problem),
    with_output_to(string(_), aleph_induce([verbose=0|Settings], Theory)).

planted_rule((good(A) :- color(A, red), size(A, big))).
trains_rule((eastbound(A) :- has_car(A, B), short(B), closed(B))).

%   Same clause up to the order of its body literals.
same_clause((H :- B), (H1 :- B1)) :-
    conj_list(B, L), conj_list(B1, L1),
    msort(L, S), msort(L1, S1),
    H-S =@= H1-S1.

conj_list((A, B), [A|Bs]) :- !, conj_list(B, Bs).
conj_list(A, [A]).

one_rule(Theory, Expected) :-
    assertion(Theory = [_]),
    Theory = [C],
    assertion(same_clause(C, Expected)).

:- begin_tests(aleph_strategies).

test(id_finds_the_planted_rule) :-
    learn(planted, [search=id], T),
    planted_rule(R), one_rule(T, R).

test(id_ends_on_trains_with_the_rule) :-
    learn(trains, [search=id], T),
    trains_rule(R), one_rule(T, R).

test(ils_finds_the_rule_of_trains) :-
    learn(trains, [search=ils], T),
    trains_rule(R), one_rule(T, R).

test(ils_one_symbol_once_cannot_say_two_cars) :-
    %   clauselength 3 on trains: has_car once gives no two-car clause
    %   either way, so ils stops after language 1 with bf's answer.
    learn(trains, [search=ils, clauselength=3], T1),
    learn(trains, [search=bf, clauselength=3], T2),
    assertion(T1 =@= T2).

test(ar_lists_the_frequent_rules) :-
    read_fixture(planted),
    with_output_to(string(_), aleph_induce([verbose=0, search=ar, pos_fraction=0.75], T)),
    planted_rule(R), one_rule(T, R),
    association_rules(Rules),
    findall(Body-P-N, ( member(rule((_ :- B), P, N, _), Rules), conj_list(B, L), msort(L, Body) ), Got0),
    msort(Got0, Got),
    %   three clauses cover 3 of the 4 positives at least: the colour, the
    %   size and both (shape covers 2)
    assertion(length(Got, 3)),
    assertion(forall(member(_-P-_, Got), P == 4)),
    assertion(memberchk([color(_, red)]-4-1, Got)),
    assertion(memberchk([size(_, big)]-4-2, Got)),
    assertion(memberchk([color(_, red), size(_, big)]-4-0, Got)).

test(ar_ends_on_trains_with_the_rule) :-
    learn(trains, [search=ar], T),
    trains_rule(R), one_rule(T, R).

test(rls_gsat_wsat_anneal_find_the_planted_rule, [forall(member(Type, [gsat, wsat, anneal]))]) :-
    learn(planted, [search=rls, rls_type=Type, tries=10, moves=5], T),
    planted_rule(R), one_rule(T, R).

test(rls_rrr_stops_at_an_acceptable_clause) :-
    %   every clause it returns covers no negative, and together they
    %   cover the four positives
    learn(planted, [search=rls, rls_type=rrr, tries=10, moves=5], T),
    assertion(T \== []),
    read_fixture(planted),
    forall(member(C, T), assertion(covers_none(C, neg))),
    assertion(covered_all(T)).

test(scs_sample_size_from_the_percentile) :-
    scs_sample_size(N),                      % log(0.05) / log(0.9), rounded up
    assertion(N == 29),
    aleph_settings:with_settings([scs_sample=7], aleph_search_strategies:scs_sample_size(N7)),
    assertion(N7 == 7).

test(scs_finds_the_planted_rule) :-
    learn(planted, [search=scs, scs_sample=60], T),
    planted_rule(R), one_rule(T, R).

test(scs_ends_on_trains) :-
    learn(trains, [search=scs, nodes=200], T),
    assertion(T \== []),
    read_fixture(trains),
    forall(member(C, T), assertion(covers_none(C, neg))).

test(scs_with_a_clauselength_distribution) :-
    %   every sampled clause has three literals: the planted rule's length
    learn(planted, [search=scs, scs_sample=30, clauselength_distribution=[1.0-3]], T),
    planted_rule(R), one_rule(T, R).

test(clauselength_distribution_type, [error(domain_error(clauselength_distribution, [a-1]))]) :-
    set(clauselength_distribution, [a-1]).

test(minposfrac_bounds_the_positives) :-
    %   animals, 15 positives: mammals and fish (4 each) are under half of
    %   the positives left, so facts; then reptiles are 4 of the 7 left
    %   and birds 3 of 3, so rules
    learn(animals, [], T0),
    assertion(length(T0, 4)),
    learn(animals, [minposfrac=0.5], T1),
    length(Facts, 8), append(Facts, Rules, T1),
    assertion(forall(member(C, Facts), C \= (_ :- _))),
    assertion(Rules = [(class(_, reptile) :- _), (class(_, bird) :- _)]).

test(random_searches_repeat_with_their_seed) :-
    learn(trains, [search=scs, rls_seed=3], T1),
    learn(trains, [search=scs, rls_seed=3], T2),
    assertion(T1 =@= T2).

test(search_false_scores_the_bottom) :-
    %   the bottom of o1 covers o1 and o3 (red, big, round) only
    learn(planted, [search=false], T),
    T = [C|_],
    assertion(same_clause(C, (good(A) :- color(A, red), size(A, big), shape(A, round)))).

test(ic_finds_the_manual_constraints) :-
    read_fixture(ic_constraints),
    constraint_search(Cs),
    assertion(memberchk((false :- human(A), male(A), female(A)), Cs)),
    assertion(memberchk((false :- human(B), not(male(B)), not(female(B))), Cs)),
    %   each holds (its body has no solution) and none is subsumed by another
    forall(member((false :- Body), Cs), assertion(\+ aleph_holds(Body))),
    assertion(length(Cs, 4)).

test(language_bounds_bf_and_df, [forall(member(S, [bf, df, ils]))]) :-
    %   grandparent needs parent/2 twice: language 1 leaves only the facts
    learn(grandparent, [search=S], T0),
    assertion(T0 = [(grandparent(_, _) :- parent(_, _), parent(_, _))]),
    learn(grandparent, [search=S, language=1], T1),
    assertion(forall(member(C, T1), ground(C))),
    learn(grandparent, [search=S, language=2], T2),
    assertion(T2 =@= T0).

test(lazy_threshold, [forall(member(S-X, [id-[], ils-[], ar-[], rls-[], bf-[language=1]]))]) :-
    %   the lazily evaluated gteq/2 gets the midpoint of 70 and 72
    learn(threshold, [search=S|X], T),
    assertion(T =@= [(accepted(A) :- score(A, B), gteq(B, 71))]).

test(ic_fills_constants_from_their_type) :-
    read_fixture(one_colour),
    constraint_search(Cs),
    assertion(Cs = [(false :- object(A), color(A, blue), color(A, red))]).

test(ic_with_the_head_inputs) :-
    %   stairs: no region is at an angle to itself, no pair at two angles;
    %   each holds for every example's region set
    read_fixture(stairs),
    constraint_search(Cs),
    assertion(length(Cs, 4)),
    assertion(memberchk((false :- class(_, A), member(B, A), angle(B, B, '0 ± 15')), Cs)),
    assertion(memberchk((false :- class(_, S), member(P, S), member(Q, S),
                                  angle(P, Q, '0 ± 15'), angle(P, Q, '90 ± 15')), Cs)).

test(ic_in_an_induce_ends) :-
    learn(stairs, [search=ic], T),
    assertion(length(T, 6)).                 % no rule: the six seeds as facts

test(ic_writes_the_good_file, [setup(tmp_file(good, G)), cleanup(delete_file(G))]) :-
    read_fixture(ic_constraints),
    set(goodfile, G),
    constraint_search(Cs),
    setup_call_cleanup(open(G, read, S), read_clauses(S, Read), close(S)),
    length(Cs, N), length(Read, N),
    assertion(N == 4),
    assertion(maplist([A, B]>>(A =@= B), Cs, Read)).

:- end_tests(aleph_strategies).

read_clauses(S, Cs) :-
    read_term(S, T, []),
    (   T == end_of_file -> Cs = [] ; Cs = [T|Cs1], read_clauses(S, Cs1) ).

aleph_holds(Body) :-
    aleph_state:problem_module(M),
    \+ \+ M:Body.

covers_none(C, neg) :-
    aleph_state:problem_module(M),
    copy_term(C, (H :- B)),
    \+ ( aleph_state:example(neg, _, H), M:B ).

covered_all(T) :-
    aleph_state:problem_module(M),
    forall(aleph_state:example(pos, _, E),
           ( member(C, T), copy_term(C, (H :- B)), H = E, M:B -> true )).
