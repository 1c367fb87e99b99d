:- module(test_decision, [test_decision/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil), [read_file_to_string/3]).
:- use_module(library(filesex), [copy_directory/2, delete_directory_and_contents/1]).

:- use_module(library(plocrl/decision)).
:- use_module(library(plocrl/results), [results_load/2]).
:- use_module(library(plocrl/experiment), [experiment_definition/3, experiment_run/3]).

/** <module> Tests of library(plocrl/decision)

The hand-made case is the experiment folder of the report's tests
(fixtures_report/exp: one trial, two classes, four real crops, its README
says what each theory proves). Exactly:

  | example            | true       | fired                  | nearest            | unknown    |
  | cereal_box_1_1_105 | cereal_box | cereal_box, coffee_mug | cereal_box (fired) | cereal_box |
  | cereal_box_1_1_145 | cereal_box | none                   | coffee_mug, 1 of 4 | unknown    |
  | coffee_mug_1_1_15  | coffee_mug | coffee_mug             | coffee_mug (fired) | coffee_mug |
  | coffee_mug_1_1_5   | coffee_mug | none                   | coffee_mug, 3 of 4 | unknown    |

On cereal_box_1_1_105 both theories fire: cereal_box's clause has the
training cover 30+/2- (Laplace 31/34 = 0.912), coffee_mug's firing clause
`n_of_parts(A, 4)` 10+/8- (11/20 = 0.55). On cereal_box_1_1_145 the best
prefix of every clause is its first literal, member/2: 1 of 4 for
cereal_box's clause (Laplace 0.912) and for coffee_mug's second clause
(20+/0-, 21/22 = 0.955), which wins the tie on quality; coffee_mug's
first clause holds 0 of 1. On coffee_mug_1_1_5 coffee_mug's second clause
proves member, normal_spherical_phi and member, not the angle: 3 of 4.
*/

test_decision :-
    run_tests([plocrl_decision]).

exp_dir('tests/prolog/fixtures_report/exp').

sets(Id, N, Set) :- findall(r(Id, I), between(1, N, I), Set).

near(X, Y) :- abs(X - Y) < 1.0e-9.

fresh_dir(D) :-
    tmp_file(decision, D),
    make_directory(D).

remove_dir(D) :-
    catch(delete_directory_and_contents(D), _, true).

% A copy of the fixture folder in D, its manifest with absolute paths (the
% fixture's are relative to it), and optionally training files.
copy_fixture(D) :-
    exp_dir(E),
    copy_directory(E, D),
    directory_file_path(E, 'scenes.pl', M0),
    read_file_to_terms(M0, Terms, []),
    file_directory_name(M0, MDir),
    absolute_file_name(MDir, AbsDir),
    directory_file_path(D, 'scenes.pl', M),
    setup_call_cleanup(open(M, write, S),
                       forall(member(scene(Id, F, O), Terms),
                              ( directory_file_path(AbsDir, F, AF0),
                                absolute_file_name(AF0, AF),
                                format(S, '~q.~n', [scene(Id, AF, O)]) )),
                       close(S)).

write_examples(File, Class, Sets) :-
    setup_call_cleanup(open(File, write, S),
                       forall(member(Set, Sets), format(S, '~q.~n', [class(Class, Set)])),
                       close(S)).

decision_of(Es, Id, Rule, D) :-
    member(example([r(Id, _)|_], _, _, ByN, ByU), Es), !,
    (   Rule == nearest -> D = ByN ; D = ByU ).

:- begin_tests(plocrl_decision, [setup(decision_flush_cache)]).

test(hand_made_decisions) :-
    exp_dir(D),
    experiment_decisions(D, [], [trial(1, Classes, Es)]),
    assertion(Classes == [cereal_box, coffee_mug]),
    length(Es, 4),
    sets(cereal_box_1_1_105, 4, CB),
    memberchk(example(CB, True, Fired, ByN, ByU), Es),
    assertion(True == cereal_box),
    assertion(Fired == [cereal_box, coffee_mug]),
    assertion(ByN == decided(cereal_box, fired(clause(cereal_box, 1, cover(30, 2))))),
    assertion(ByU == ByN),
    decision_of(Es, cereal_box_1_1_145, nearest, N145),
    assertion(N145 == decided(coffee_mug, nearest(clause(coffee_mug, 2, cover(20, 0)), 1, 4))),
    decision_of(Es, cereal_box_1_1_145, unknown, U145),
    assertion(U145 == decided(unknown, none)),
    decision_of(Es, coffee_mug_1_1_15, unknown, U15),
    assertion(U15 == decided(coffee_mug, fired(clause(coffee_mug, 2, cover(20, 0))))),
    decision_of(Es, coffee_mug_1_1_5, nearest, N5),
    assertion(N5 == decided(coffee_mug, nearest(clause(coffee_mug, 2, cover(20, 0)), 3, 4))),
    decision_of(Es, coffee_mug_1_1_5, unknown, U5),
    assertion(U5 == decided(unknown, none)).

% Each test example's proofs are one cache entry: a second decision of
% the same folder proves nothing again and decides alike; a flushed cache
% is filled anew.
test(examples_cached_once) :-
    exp_dir(D),
    decision_flush_cache,
    experiment_decisions(D, [], Ds1),
    aggregate_all(count, plocrl_decision:example_cache_(_, _, _), N1),
    experiment_decisions(D, [], Ds2),
    aggregate_all(count, plocrl_decision:example_cache_(_, _, _), N2),
    assertion(N1 == 4),
    assertion(N2 == 4),
    assertion(Ds1 =@= Ds2),
    decision_flush_cache,
    assertion(\+ plocrl_decision:example_cache_(_, _, _)),
    experiment_decisions(D, [threads(2)], Ds3),
    assertion(Ds3 =@= Ds1).

% The same crops with the training covers swapped: coffee_mug's
% n_of_parts(A, 4) is now the better clause and decides the cereal box.
test(better_training_laplace_decides) :-
    exp_dir(D),
    results_load(D, Rs0),
    maplist(swap_stats, Rs0, Rs),
    results_decisions(D, Rs, [], [trial(1, _, Es)]),
    decision_of(Es, cereal_box_1_1_105, nearest, Dn),
    assertion(Dn == decided(coffee_mug, fired(clause(coffee_mug, 1, cover(30, 2))))).

swap_stats(result(T, cereal_box, Ps0), result(T, cereal_box, Ps)) :- !,
    selectchk(clause_stats(_), Ps0, clause_stats([clause(10, 8, 5)]), Ps).
swap_stats(result(T, coffee_mug, Ps0), result(T, coffee_mug, Ps)) :- !,
    selectchk(clause_stats(_), Ps0, clause_stats([clause(30, 2, 2), clause(20, 0, 5)]), Ps).

test(hand_made_tables) :-
    exp_dir(D),
    results_load(D, Rs),
    experiment_decisions(D, [], Ds),
    decision_tables(Rs, Ds, Tables),
    memberchk(decision_confusion_unknown-table(HU, RU), Tables),
    assertion(HU == ['True class', cereal_box, coffee_mug, unknown]),
    assertion(RU == [[cereal_box, 1, 0, 1], [coffee_mug, 0, 1, 1]]),
    memberchk(decision_confusion_nearest-table(_, RN), Tables),
    assertion(RN == [[cereal_box, 1, 1, 0], [coffee_mug, 0, 2, 0]]),
    memberchk(decision_multiclass-table(_, [Row]), Tables),
    Row = [1, 4, Report, Nearest, Unknown, Several, None],
    assertion(near(Report, 50.0)),
    assertion(near(Nearest, 75.0)),
    assertion(near(Unknown, 50.0)),
    assertion(Several-None == 1-2),
    memberchk(decision_summary-table(_, [[_, pm(R, 0.0)], [_, pm(N, 0.0)], [_, pm(U, 0.0)]]),
              Tables),
    assertion(near(R, 50.0)), assertion(near(N, 75.0)), assertion(near(U, 50.0)),
    % nearest: cereal_box decided once, rightly (precision 1), of 2 (recall 1/2);
    % coffee_mug decided 3 times, 2 rightly, both of its examples found
    memberchk(decision_classes-table(_, CRows), Tables),
    memberchk([cereal_box, pm(P1, _), pm(R1, _), pm(P2, _), pm(R2, _), _, _], CRows),
    assertion(near(P1, 100.0)), assertion(near(R1, 50.0)),
    assertion(near(P2, 100.0)), assertion(near(R2, 50.0)),
    memberchk([coffee_mug, pm(P3, _), pm(R3, _), pm(P4, _), pm(R4, _), pm(BP, _), pm(BR, _)], CRows),
    assertion(near(P3, 200 / 3)), assertion(near(R3, 100.0)),
    assertion(near(P4, 100.0)), assertion(near(R4, 50.0)),
    assertion(near(BP, 50.0)), assertion(near(BR, 50.0)).

% write_decision_tables/2 on a copy of the folder: every table as
% Markdown and CSV.
test(write_tables, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    directory_file_path(D, exp, E),
    copy_fixture(E),
    results_load(E, Rs),
    write_decision_tables(E, Rs),
    forall(member(N, [decision_multiclass, decision_summary, decision_classes,
                      decision_confusion_nearest, decision_confusion_unknown]),
           forall(member(X, [md, csv]),
                  ( file_name_extension(N, X, B), directory_file_path(E, B, F),
                    assertion(exists_file(F)) ))),
    directory_file_path(E, 'decision_confusion_unknown.md', CU),
    read_file_to_string(CU, TU, []),
    assertion(sub_string(TU, _, _, _, "| cereal_box | 1 | 0 | 1 |")),
    directory_file_path(E, 'decision_summary.csv', CS),
    read_file_to_string(CS, TS, []),
    assertion(sub_string(TS, _, _, _, "\"Decision, none fired: nearest\",75.0,0.0")).

% Without clause_stats the covers are proved on the training files:
% cereal_box.f {145, 5}, .n {105, 15}: its clause covers 105 only, 0+/1-
% (1/3); coffee_mug.f {105, 15}, .n {145, 5}: n_of_parts(A, 4) covers
% 105 (1+/0-, 2/3), its second clause 15 (1+/0-). So coffee_mug now wins
% on the cereal box.
test(training_files_fallback, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    directory_file_path(D, exp, E),
    copy_fixture(E),
    sets(cereal_box_1_1_105, 4, S105), sets(cereal_box_1_1_145, 3, S145),
    sets(coffee_mug_1_1_15, 3, S15), sets(coffee_mug_1_1_5, 2, S5),
    atomic_list_concat([E, '/trial_1/cereal_box/cereal_box.f'], CF),
    atomic_list_concat([E, '/trial_1/cereal_box/cereal_box.n'], CN),
    atomic_list_concat([E, '/trial_1/coffee_mug/coffee_mug.f'], MF),
    atomic_list_concat([E, '/trial_1/coffee_mug/coffee_mug.n'], MN),
    write_examples(CF, cereal_box, [S145, S5]),
    write_examples(CN, cereal_box, [S105, S15]),
    write_examples(MF, coffee_mug, [S105, S15]),
    write_examples(MN, coffee_mug, [S145, S5]),
    results_load(E, Rs0),
    maplist([result(T, C, Ps0), result(T, C, Ps)]>>exclude(=(clause_stats(_)), Ps0, Ps), Rs0, Rs),
    results_decisions(E, Rs, [], [trial(1, _, Es)]),
    decision_of(Es, cereal_box_1_1_105, unknown, D105),
    assertion(D105 == decided(coffee_mug, fired(clause(coffee_mug, 1, cover(1, 0))))),
    decision_of(Es, coffee_mug_1_1_15, unknown, D15),
    assertion(D15 == decided(coffee_mug, fired(clause(coffee_mug, 2, cover(1, 0))))).

% The choice alone, on constructed candidates cand(Class, Pos, Held, Len, Q).
test(choose_best_laplace) :-
    decision_choose([cand(a, 1, 2, 2, cover(5, 5)), cand(b, 2, 3, 3, cover(9, 1)),
                     cand(c, 3, 1, 3, cover(100, 0))], unknown, C),
    assertion(C = fired(cand(b, 2, _, _, _))).

test(choose_tie_theory_order) :-
    decision_choose([cand(b, 2, 1, 1, cover(1, 1)), cand(a, 3, 1, 1, cover(3, 3))], nearest, C),
    assertion(C = fired(cand(b, 2, _, _, _))).

test(choose_unrecorded_last) :-
    decision_choose([cand(a, 1, 1, 1, unknown), cand(b, 2, 1, 1, cover(0, 50))], unknown, C),
    assertion(C = fired(cand(b, 2, _, _, _))),
    decision_choose([cand(a, 1, 1, 1, unknown), cand(b, 2, 1, 1, unknown)], unknown, C2),
    assertion(C2 = fired(cand(a, 1, _, _, _))).

test(choose_nearest_share_then_quality) :-
    Cs = [cand(a, 1, 1, 4, cover(50, 0)), cand(b, 2, 2, 4, cover(1, 3)),
          cand(c, 3, 1, 2, cover(9, 0)), cand(d, 4, 0, 1, cover(99, 0))],
    decision_choose(Cs, nearest, C),
    assertion(C = nearest(cand(c, 3, _, _, _))),        % 1/2 ties b's 2/4, better Laplace
    decision_choose(Cs, unknown, U),
    assertion(U == none).

test(choose_nothing_near) :-
    decision_choose([cand(a, 1, 0, 3, cover(1, 0))], nearest, C),
    assertion(C == none),
    decision_choose([], nearest, C2),
    assertion(C2 == none).

% A theory may hold ground facts (uncovered positives the engine added):
% such a fact fires on its own example only, and is not near any other.
test(ground_fact_clause) :-
    Fact = (class(ball, [r(s1, 1), r(s1, 2)]) :- true),
    clause_prefix(user, Fact, [r(s1, 1), r(s1, 2)], 10, Own, _),
    assertion(Own == 0),
    clause_prefix(user, Fact, [r(s2, 1)], 10, Other, _),
    assertion(Other == -1),
    decision_choose([cand(ball, 1, Other, 0, cover(1, 0))], nearest, C),
    assertion(C == none),
    decision_choose([cand(ball, 1, Own, 0, cover(1, 0))], nearest, C2),
    assertion(C2 = fired(cand(ball, 1, _, _, _))).

test(bad_rule, [error(domain_error(decision_rule, maybe))]) :-
    decision_choose([], maybe, _).

test(bad_time_limit, [error(domain_error(positive_time_limit, 0))]) :-
    exp_dir(D),
    experiment_decisions(D, [time_limit(0)], _).

test(no_results, [setup(fresh_dir(D)), cleanup(remove_dir(D)),
                  error(existence_error(experiment_folder, D))]) :-
    experiment_decisions(D, [], _).

% A real run: the tiny experiment of the runner's tests (2 classes of the
% embedded frames, 2 trials). The decision's firing sets agree with the
% saved binary counts of every result, each test example is decided once,
% one firing class decides for itself, and `nearest` is never worse.
test(real_tiny_run, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    experiment_definition('tests/prolog/fixtures_runner/experiments.pl', tiny,
                          experiment(tiny, Os0)),
    append(Os0, [out(D)], Os),
    experiment_run(experiment(tiny, Os), [threads(1), quiet(true), verbose(false)],
                   report(_, Rs, _, [], _)),
    length(Rs, 4),
    experiment_decisions(D, [], Ds),
    length(Ds, 2),
    forall(member(result(T, C, Ps), Rs),
           ( memberchk(trial(T, _, Es), Ds),
             memberchk(tp(TP), Ps), memberchk(fp(FP), Ps),
             memberchk(fn(FN), Ps), memberchk(tn(TN), Ps),
             aggregate_all(count, ( member(example(_, C, F, _, _), Es), memberchk(C, F) ), TP1),
             aggregate_all(count, ( member(example(_, C1, F, _, _), Es), C1 \== C,
                                    memberchk(C, F) ), FP1),
             aggregate_all(count, member(example(_, C, _, _, _), Es), NPos),
             length(Es, NE),
             assertion(TP1-FP1 == TP-FP),
             assertion(NPos =:= TP + FN),
             assertion(NE =:= TP + FP + FN + TN) )),
    forall(( member(trial(_, _, Es), Ds), member(example(_, _, [F1], ByN, ByU), Es) ),
           assertion(ByN-ByU = decided(F1, fired(_))-decided(F1, fired(_)))),
    decisions_decided(Ds, nearest, DN),
    decisions_decided(Ds, unknown, DU),
    aggregate_all(count, member(decided(_, X, X, _), DN), RightN),
    aggregate_all(count, member(decided(_, X, X, _), DU), RightU),
    assertion(RightN >= RightU),
    write_decision_tables(D, Rs),
    directory_file_path(D, 'decision_summary.md', SF),
    assertion(exists_file(SF)).

:- end_tests(plocrl_decision).
