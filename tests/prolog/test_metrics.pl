:- module(test_metrics, [test_metrics/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(plocrl/metrics)).

/** <module> Tests of library(plocrl/metrics) on hand-made confusion matrices

Two classes, two trials. The expected numbers were worked out by hand with
exact fractions:

  | trial | class | TP | FP | FN | TN | acc   | prec | rec  | rules | compr |
  | 1     | ball  | 8  | 2  | 2  | 38 | 46/50 | 4/5  | 4/5  | 2     | 5     |
  | 2     | ball  | 5  | 0  | 5  | 20 | 25/30 | 1    | 1/2  | 1     | 3     |
  | 1     | cup   | 3  | 0  | 1  | 46 | 49/50 | 1    | 3/4  | 0     | 0     |
  | 2     | cup   | 0  | 0  | 0  | 30 | 1     | 1    | 1    | 1     | 3.5   |

ball trial 1 has clause_stats [clause(10,1,4), clause(5,0,2)]: compressions
10-1-4+1 = 6 and 5-0-2+1 = 4, average 5. Weighted by test size (50, 30):
ball accuracy (46 + 25) / 80 = 0.8875, sd sqrt((50 * 0.0325^2 + 30 *
0.0541667^2) / 80) = 0.0419573. Multi-class accuracy: trial 1 (8 + 3) /
(10 + 4) = 11/14, trial 2 5/10; weighted by 14 and 10: 16/24.

The multi-class decision (decided/4 terms, decided/1 below), by hand:
trial 1 (4 examples): ball->ball, ball->cup, cup->cup, cup->unknown: 2/4;
trial 2 (6): ball->ball twice, cup->ball, cup->cup twice, ball->unknown:
4/6; weighted by 4 and 6: 0.6, sd sqrt((4 * 0.1^2 + 6 * (1/15)^2) / 10) =
0.0816497. Confusion (rows ball, cup; columns ball, cup, unknown):
[[3, 1, 1], [1, 3, 1]]. ball as binary: trial 1 TP 1 FP 0 FN 1 TN 2
(precision 1, recall 1/2), trial 2 TP 2 FP 1 FN 1 TN 2 (2/3, 2/3):
precision 0.8 ± 0.1632993, recall 0.6 ± 0.0816497; cup: trial 1 TP 1
FP 1 FN 1 (1/2, 1/2), trial 2 TP 2 FP 0 FN 1 (1, 2/3): precision 0.8 ±
0.2449490, recall 0.6 ± 0.0816497.
*/

test_metrics :-
    run_tests([plocrl_metrics]).

results([ result(1, ball, [tp(8), fp(2), fn(2), tn(38),
                           clause_stats([clause(10, 1, 4), clause(5, 0, 2)])]),
          result(2, ball, [tp(5), fp(0), fn(5), tn(20), rules(1), compression(3)]),
          result(1, cup, [tp(3), fp(0), fn(1), tn(46), clause_stats([])]),
          result(2, cup, [tp(0), fp(0), fn(0), tn(30), rules(1), compression(3.5)])
        ]).

expected(ball, accuracy,    0.8875,   0.04195731958391368).
expected(ball, precision,   0.875,    0.09682458365518543).
expected(ball, recall,      0.6875,   0.14523687548277814).
expected(ball, rules,       1.625,    0.4841229182759271).
expected(ball, compression, 4.25,     0.9682458365518543).
expected(cup,  accuracy,    0.9875,   0.009682458365518542).
expected(cup,  precision,   1.0,      0.0).
expected(cup,  recall,      0.84375,  0.12103072956898178).
expected(cup,  rules,       0.375,    0.4841229182759271).
expected(cup,  compression, 1.3125,   1.6944302139657448).
expected(all,  accuracy,    0.9375,   0.058541295965611605).
expected(all,  precision,   0.9375,   0.09270248108869579).
expected(all,  recall,      0.765625, 0.15483736427296868).
expected(all,  rules,       1.0,      0.7905694150420949).
expected(all,  compression, 2.78125,  2.0153221671732786).

near(X, Y) :- abs(X - Y) < 1.0e-9.

decided([ decided(1, ball, ball, 1), decided(1, ball, cup, 2), decided(1, cup, cup, 1),
          decided(1, cup, unknown, 0),
          decided(2, ball, ball, 1), decided(2, cup, ball, 2), decided(2, cup, cup, 1),
          decided(2, cup, cup, 1), decided(2, ball, unknown, 0), decided(2, ball, ball, 3) ]).

:- begin_tests(plocrl_metrics).

test(measures, [forall(member(C-A-P-R, [ confusion(8,2,2,38)-0.92-0.8-0.8,
                                          confusion(5,0,5,20)-0.8333333333333334-1-0.5,
                                          confusion(0,0,4,6)-0.6-0.0-0.0,
                                          confusion(0,0,0,30)-1-1.0-1.0,
                                          confusion(0,3,0,7)-0.7-0.0-1.0 ]))]) :-
    confusion_measures(C, measures(GA, GP, GR)),
    assertion(near(GA, A)), assertion(near(GP, P)), assertion(near(GR, R)).

test(empty_test_set, [error(domain_error(non_empty_test_set, confusion(0,0,0,0)))]) :-
    confusion_measures(confusion(0,0,0,0), _).

test(negative_count, [error(type_error(nonneg, -1))]) :-
    confusion_measures(confusion(-1,0,0,3), _).

test(clause_length, [Ls == [1, 1, 2, 4]]) :-
    maplist(clause_length,
            [ class(ball, _), (class(ball, _) :- true), (class(ball, S) :- member(_, S)),
              (class(ball, S2) :- member(A, S2), member(B, S2), angle(A, B, '90 ± 15')) ],
            Ls).

test(compression_average) :-
    compression_average([clause(10, 1, 4), clause(5, 0, 2)], C),
    assertion(near(C, 5)),
    compression_average([], C0),
    assertion(C0 == 0.0).

test(weighted_mean_std) :-
    weighted_mean_std([0.92-50, 0.8333333333333334-30], M, S),
    assertion(near(M, 0.8875)),
    assertion(near(S, 0.04195731958391368)),
    weighted_mean_std([7-3], M1, S1),
    assertion(near(M1, 7)), assertion(near(S1, 0)).

test(zero_weights, [error(domain_error(positive_total_weight, [1-0]))]) :-
    weighted_mean_std([1-0], _, _).

test(class_summaries, [forall(member(Class, [ball, cup]))]) :-
    results(Rs),
    class_summary(Rs, Class, Summary),
    forall(expected(Class, M, Mean, Sd),
           ( memberchk(M-pm(GM, GS), Summary),
             assertion(near(GM, Mean)), assertion(near(GS, Sd)) )).

test(overall_summary) :-
    results(Rs),
    overall_summary(Rs, Summary),
    forall(expected(all, M, Mean, Sd),
           ( memberchk(M-pm(GM, GS), Summary),
             assertion(near(GM, Mean)), assertion(near(GS, Sd)) )).

test(multiclass_accuracy) :-
    results(Rs),
    multiclass_accuracy(Rs, PerTrial, pm(M, S)),
    PerTrial = [1-A1, 2-A2],
    assertion(near(A1, 11/14)),
    assertion(near(A2, 0.5)),
    assertion(near(M, 16/24)),
    assertion(near(S, 0.14085904245475275)).

test(missing_property, [error(existence_error(result_property, tn), _)]) :-
    class_summary([result(1, a, [tp(1), fp(0), fn(0)])], a, _).

test(no_class_results, [error(existence_error(class_results, bowl), _)]) :-
    results(Rs),
    class_summary(Rs, bowl, _).

test(table_7_2_markdown) :-
    results(Rs),
    table_7_2(['1'-Rs], H, Rows),
    with_output_to(string(Md), format_table(current_output, markdown, H, Rows)),
    assertion(Md == "| Experiment | Accuracy (%) | Precision (%) | Recall (%) | Number of Rules | Compression Average |\n\c
                     | --- | --- | --- | --- | --- | --- |\n\c
                     | 1 | 93.75±5.85 | 93.75±9.27 | 76.56±15.48 | 1.00±0.79 | 2.78±2.02 |\n").

test(table_7_3_rows) :-
    results(Rs),
    table_7_3(['1'-Rs, '5'-Rs], H, Rows),
    assertion(H = ['Object', 'Experiment'|_]),
    maplist([[C, E|_], C-E]>>true, Rows, Keys),
    assertion(Keys == [ball-'1', ball-'5', cup-'1', cup-'5']),
    Rows = [[ball, '1', pm(A, SA)|_]|_],
    assertion(near(A, 88.75)), assertion(near(SA, 4.195731958391368)).

test(table_7_6) :-
    results(Rs),
    table_7_6([ 'PLOCRL config 1'-['Dataset 1'-Rs],
                'Baseline'-['Dataset 1'-Rs, 'Dataset 2'-Rs] ], H, Rows),
    assertion(H == ['Method', 'Dataset 1', 'Dataset 2']),
    Rows = [['PLOCRL config 1', pm(M, _), Missing], ['Baseline', _, pm(_, _)]],
    assertion(near(M, 66.66666666666667)),
    assertion(Missing == '-').

test(csv_output) :-
    with_output_to(string(Csv),
                   format_table(current_output, csv, ['Experiment', 'Accuracy (%)', 'Note'],
                                [['1', pm(93.75, 5.854129596561), 'a,b']])),
    assertion(Csv == "Experiment,Accuracy (%) mean,Accuracy (%) sd,Note\r\n1,93.75,5.85413,\"a,b\"\r\n").

test(write_table_file, [setup(tmp_file(tab, F)), cleanup(delete_file(F))]) :-
    results(Rs),
    trials_table(Rs, H, Rows),
    write_table(F, markdown, H, Rows),
    read_file_to_string(F, S, []),
    split_string(S, "\n", "", Lines),
    assertion(length(Lines, 7)),   % header, rule, 4 rows, final ""
    nth1(3, Lines, L3),
    assertion(L3 == "| 1 | ball | 8 | 2 | 2 | 38 | 92.00 | 80.00 | 80.00 | 2 | 5.00 |").

test(bad_row_length, [error(domain_error(row_of_length(2), [a]))]) :-
    format_table(current_output, markdown, [x, y], [[a]]).

test(decision_accuracy) :-
    decided(D),
    decision_accuracy(D, PerTrial, pm(M, S)),
    PerTrial = [1-A1, 2-A2],
    assertion(near(A1, 0.5)), assertion(near(A2, 4/6)),
    assertion(near(M, 0.6)), assertion(near(S, 0.08164965809277258)).

test(decision_confusion) :-
    decided(D),
    decision_confusion(D, [ball, cup], M),
    assertion(M == [[3, 1, 1], [1, 3, 1]]).

test(decision_confusion_foreign_class, [error(domain_error(decided_class([ball]), cup))]) :-
    decision_confusion([decided(1, ball, cup, 1)], [ball], _).

test(decision_class_measures) :-
    decided(D),
    decision_class_measures(D, ball, [precision-pm(BP, BPS), recall-pm(BR, BRS)]),
    assertion(near(BP, 0.8)), assertion(near(BPS, 0.16329931618554522)),
    assertion(near(BR, 0.6)), assertion(near(BRS, 0.08164965809277258)),
    decision_class_measures(D, cup, [precision-pm(CP, CPS), recall-pm(CR, _)]),
    assertion(near(CP, 0.8)), assertion(near(CPS, 0.2449489742783178)),
    assertion(near(CR, 0.6)).

test(decision_empty, [error(domain_error(non_empty_decisions, []))]) :-
    decision_accuracy([], _, _).

% Beside the report's measure of the same trials (11/14 and 5/10); the
% second rule here is the first with cup->unknown decided as cup.
test(decision_tables) :-
    results(Rs), decided(D1),
    maplist([decided(T, C, P0, N), decided(T, C, P, N)]>>
                ( P0 == unknown, C == cup -> P = cup ; P = P0 ), D1, D2),
    decision_tables_of(Rs, [ball, cup], [nearest-D2, unknown-D1], Tables),
    memberchk(decision_multiclass-table(MH, MRows), Tables),
    assertion(MH == ['Trial', 'Test examples', 'Report multi-class accuracy (%)',
                     'Decision, none fired: nearest (%)', 'Decision, none fired: unknown (%)',
                     'Several classes fired', 'No class fired']),
    MRows = [[1, 4, R1, N1, U1, 1, 1], [2, 6, R2, N2, U2, 2, 1]],
    assertion(near(R1, 1100 / 14)), assertion(near(N1, 75.0)), assertion(near(U1, 50.0)),
    assertion(near(R2, 50.0)), assertion(near(N2, 400 / 6)), assertion(near(U2, 400 / 6)),
    memberchk(decision_summary-table(_, [[_, pm(RM, _)], [_, pm(NM, _)], [_, pm(UM, _)]]), Tables),
    assertion(near(RM, 1600 / 24)), assertion(near(NM, 70.0)), assertion(near(UM, 60.0)),
    memberchk(decision_confusion_unknown-table(XH, XRows), Tables),
    assertion(XH == ['True class', ball, cup, unknown]),
    assertion(XRows == [[ball, 3, 1, 1], [cup, 1, 3, 1]]),
    memberchk(decision_confusion_nearest-table(_, XRows2), Tables),
    assertion(XRows2 == [[ball, 3, 1, 1], [cup, 1, 4, 0]]),
    memberchk(decision_classes-table(CH, CRows), Tables),
    length(CH, 7),
    memberchk([ball, _, _, pm(P, _), pm(R, _), pm(BinP, _), pm(BinR, _)], CRows),
    assertion(near(P, 80.0)), assertion(near(R, 60.0)),
    assertion(near(BinP, 87.5)), assertion(near(BinR, 68.75)),
    with_output_to(string(Md), format_table(current_output, markdown, XH, XRows)),
    assertion(sub_string(Md, _, _, _, "| cup | 1 | 3 | 1 |")).

:- end_tests(plocrl_metrics).
