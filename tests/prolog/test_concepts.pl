/*  Knowledge accumulation: a concept learned first is background for the
    next problem. The engine's own form (tests/prolog/aleph/accumulate:
    dot/1 learned, written by write_rules/1 and consulted by flag.b, where
    flag/1 needs more literals than clauselength allows without it), the
    same plain background file read by two problems in one process, and
    library(plocrl/concepts) turning a tree run's class rules on real
    frames into a predicate of their region sets.
*/
:- module(test_concepts, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(filesex)).
:- use_module(library(aleph)).
:- use_module(library(plocrl/concepts)).
:- use_module(library(plocrl/experiment)).
:- use_module(library(plocrl/results)).

fixture_dir(D) :-
    module_property(test_concepts, file(Here)),
    file_directory_name(Here, TD),
    directory_file_path(TD, 'aleph/accumulate', D).

copy_fixture(To) :-
    tmp_file(plocrl_accumulate, To),
    fixture_dir(From),
    copy_directory(From, To).

quietly(G) :- with_output_to(string(_), G).

:- begin_tests(knowledge_accumulation).

test(flag_with_the_learned_dot, [setup(copy_fixture(D)), cleanup(delete_directory_and_contents(D))]) :-
    directory_file_path(D, dot, Dot), directory_file_path(D, flag, Flag),
    directory_file_path(D, 'hyp_dot.pl', Hyp),
    quietly(( read_all(Dot), induce(DotTheory), write_rules(Hyp) )),
    assertion(DotTheory = [(dot(A) :- colour(A, red), shape(A, round))]),
    quietly(( read_all(Flag), induce(T) )),
    assertion(T = [(flag(O) :- Body)]),
    T = [(flag(O) :- Body)],
    % two distinct parts of the object, each a dot
    conj_list(Body, Ls),
    assertion(msort_variant(Ls, [different(_, _), dot(_), dot(_), has(O, _), has(O, _)])),
    aleph:rule_cover((flag(O) :- Body), P, N),
    assertion(P-N == 3-0).

test(flag_without_the_concept, [setup(copy_fixture(D)), cleanup(delete_directory_and_contents(D))]) :-
    % the concept not learned (dot/1 never holds): no clause of at most
    % clauselength literals separates the flags, so ground facts remain
    directory_file_path(D, flag, Flag),
    directory_file_path(D, 'hyp_dot.pl', Hyp),
    setup_call_cleanup(open(Hyp, write, S), format(S, "dot(_) :- fail.~n", []), close(S)),
    quietly(( read_all(Flag), induce(T) )),
    assertion(( member(F, T), F = flag(_), ground(F) )).

test(one_background_file_in_two_problems, [setup(copy_fixture(D)), cleanup(delete_directory_and_contents(D))]) :-
    % dot.b and flag.b both consult parts.pl: each problem reads its own copy
    directory_file_path(D, dot, Dot), directory_file_path(D, flag, Flag),
    directory_file_path(D, 'hyp_dot.pl', Hyp),
    setup_call_cleanup(open(Hyp, write, S), format(S, "dot(_) :- fail.~n", []), close(S)),
    quietly(read_all(Dot)),
    aleph_state:problem_module(M1), assertion(M1:has(o1, p11)),
    quietly(read_all(Flag)),
    aleph_state:problem_module(M2), assertion(M1 \== M2),
    assertion(M2:has(o1, p11)), assertion(M2:colour(p11, red)).

:- end_tests(knowledge_accumulation).

msort_variant(Ls, Expected) :-
    maplist([L, K]>>(functor(L, N, A), K = N/A-L), Ls, KLs),
    msort(KLs, Sorted), pairs_values(Sorted, Vs),
    Vs = Expected.

conj_list((A, B), [A|Bs]) :- !, conj_list(B, Bs).
conj_list(A, [A]).

:- begin_tests(plocrl_concepts, [cleanup(( retract(tree_run(D)) -> delete_directory_and_contents(D) ; true ))]).

:- dynamic tree_run/1.

run_tree(Out) :-
    (   tree_run(Out) -> true
    ;   tmp_file(plocrl_concept_run, Out), make_directory(Out),
        module_property(test_concepts, file(Here)),
        file_directory_name(Here, TD),
        directory_file_path(TD, 'fixtures_tree/experiments.pl', F),
        experiment_definition(F, tree6, experiment(N, Os0)),
        exclude([O]>>functor(O, trials, 1), Os0, Os1),
        append(Os1, [trials(1), out(Out)], Os),
        experiment_run(experiment(N, Os), [quiet(true), verbose(false)], _),
        assertz(tree_run(Out))
    ).

test(concept_holds_where_the_rules_fire,
     [setup(tmp_file(concept, File0)), cleanup(catch(delete_file(File0), _, true))]) :-
    run_tree(Out),
    directory_file_path(Out, trial_1, Trial),
    file_name_extension(File0, pl, File),
    write_concept(Trial, spray, spray_like, File),
    assertion(exists_file(File)),
    theory_concept(Trial, spray, spray_like, Clauses),
    assertion(Clauses \== []),
    forall(member(C, Clauses), assertion(( C = (H :- _) -> functor(H, spray_like, 1) ; functor(C, spray_like, 1) ))),
    % loaded in a module of its own, spray_like/1 holds on the test sets
    % the tree decides are spray, and on no other
    concept_test:consult(File),
    results_load(Out, Rs),
    memberchk(result(1, spray, Ps), Rs),
    memberchk(tp(TP), Ps), memberchk(fp(FP), Ps),
    format(atom(TF), '~w/trial_1/multiclass_tree/test.f', [Out]),
    read_file_to_terms(TF, Test, []),
    aggregate_all(count, ( member(class(spray, S), Test), concept_test:spray_like(S) ), TP1),
    aggregate_all(count, ( member(class(K, S), Test), K \== spray, concept_test:spray_like(S) ), FP1),
    assertion(TP1-FP1 == TP-FP).

test(no_rules_of_the_class, [error(existence_error(class_rules, nothing))]) :-
    run_tree(Out),
    directory_file_path(Out, trial_1, Trial),
    theory_concept(Trial, nothing, x, _).

:- end_tests(plocrl_concepts).
