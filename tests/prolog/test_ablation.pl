:- module(test_ablation, [test_ablation/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(filesex)).
:- use_module(library(readutil)).
:- use_module(library(csv)).
:- use_module(library(plocrl/experiments_path)).
:- use_module(plocrl_experiments(ablation)).
:- use_module(library(plocrl/experiment)).
:- use_module(library(plocrl/metrics), [multiclass_accuracy/3, class_summary/3]).

/** <module> Tests of the ablation table on a tiny real group

A definitions file written per test into a fresh folder: the tiny real
experiment of tests/prolog/fixtures_runner (2 classes of the embedded
uw-objects frames, 2 trials), a variant whose spec does not exist (not
run, not an error) and the SVM baseline on the tiny experiment's split.
The table's figures are those of library(plocrl/metrics) on the saved
results; a second run does nothing new and writes the same tables.
*/

test_ablation :-
    run_tests([ablation]).

fresh_dir(D) :- tmp_file(plocrl_ablation, D), make_directory(D).
remove_dir(D) :- catch(delete_directory_and_contents(D), _, true).

write_definitions(D, File) :-
    module_property(test_ablation, file(Here)),
    file_directory_name(Here, TDir),
    directory_file_path(TDir, 'fixtures_runner/experiments.pl', F),
    experiment_definition(F, tiny, experiment(tiny, Os0)),
    directory_file_path(D, 'tiny', TinyOut),
    directory_file_path(D, 'missing', MissOut),
    directory_file_path(D, 'baseline', BOut),
    append(Os0, [out(TinyOut)], Os1),
    exclude([spec(_)]>>true, Os0, Os2),
    append(Os2, [spec('no_such_spec_file.b'), out(MissOut)], Os3),
    directory_file_path(D, 'ablation.pl', File),
    setup_call_cleanup(open(File, write, S),
                       ( format(S, '~q.~n', [ablation(tiny, 'tiny group',
                                                      [ 'config5' - abl_tiny,
                                                        'missing spec' - abl_missing ],
                                                      baseline(BOut, abl_tiny))]),
                         format(S, '~q.~n', [experiment(abl_tiny, Os1)]),
                         format(S, '~q.~n', [experiment(abl_missing, Os3)]) ),
                       close(S)).

:- begin_tests(ablation).

test(table_of_a_tiny_group, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    write_definitions(D, File),
    with_output_to(string(_),
                   ablation_run(File, [table_dir(D), threads(2), quiet(true), verbose(false)])),
    ablation_rows(File, tiny, Rows),
    Rows = [ row(_, abl_tiny, TOut, done(4), TRs),
             row(_, abl_missing, _, not_run, []),
             row(_, baseline, _, done(4), BRs) ],
    directory_file_path(D, tiny, TOut0),
    assertion(TOut == TOut0),
    % the summary row's figures are the metrics' on the saved results
    ablation_tables('tiny group', Rows, [summary-table(H1, [R1, R2, R3]), classes-table(H2, [C1|_])]),
    length(H1, 9),
    multiclass_accuracy(TRs, _, pm(M, _)),
    R1 = ['config5', 2, pm(M1, _), _, pm(Rules, _), PerJob, Total, pm(Same, _), '-'],
    assertion(abs(Same - M1) < 1e-9),
    assertion(abs(M1 - M * 100) < 1e-9),
    assertion(Rules >= 0),
    assertion(Total > 0),
    assertion(abs(PerJob - Total / 4) < 1e-9),
    assertion(R2 = ['missing spec', 'not run'|_]),
    % the baseline's report measure is its true multi-class accuracy
    multiclass_accuracy(BRs, _, pm(BM, _)),
    R3 = [_, 2, pm(B1, _), pm(B2, _), '-'|_],
    assertion(abs(B1 - BM * 100) < 1e-9),
    assertion(abs(B2 - B1) < 1e-9),
    assertion(H2 == ['Variant', 'ball precision (%)', 'ball recall (%)',
                     'cereal_box precision (%)', 'cereal_box recall (%)']),
    class_summary(TRs, ball, BallSum),
    memberchk(precision-pm(BP, _), BallSum),
    C1 = [_, pm(CP, _)|_],
    assertion(abs(CP - BP * 100) < 1e-9),
    % files
    directory_file_path(D, 'ablation.md', AllMd),
    read_file_to_string(AllMd, Text, []),
    assertion(sub_string(Text, _, _, _, "| config5 | 2 |")),
    assertion(sub_string(Text, _, _, _, "| missing spec | not run |")),
    directory_file_path(D, 'tiny.csv', Csv),
    csv_read_file(Csv, [Header|CsvRows], []),
    assertion(length(CsvRows, 3)),
    Header =.. [_|HCells],
    % every mean±sd column is two CSV columns
    assertion(length(HCells, 13)),   % no validation figures here: one column
    % a second run has nothing left to do and writes the same table
    with_output_to(string(Out2),
                   ablation_run(File, [table_dir(D), threads(2), quiet(true), verbose(false)])),
    assertion(sub_string(Out2, _, _, _, "(0 new, 0 failed)")),
    read_file_to_string(AllMd, Text2, []),
    assertion(Text2 == Text).

%   A second group, "other", of the missing-spec variant alone, its
%   baseline never run: no results.
add_other_group(D, File) :-
    directory_file_path(D, 'other_baseline', BOut),
    setup_call_cleanup(open(File, append, S),
                       format(S, '~q.~n', [ablation(other, 'other group',
                                                    [ 'missing spec' - abl_missing ],
                                                    baseline(BOut, abl_tiny))]),
                       close(S)).

test(only_keeps_the_other_groups_tables, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    write_definitions(D, File),
    add_other_group(D, File),
    with_output_to(string(_),
                   ablation_run(File, [only(tiny), table_dir(D), threads(2), quiet(true),
                                       verbose(false)])),
    directory_file_path(D, 'ablation.md', AllMd),
    read_file_to_string(AllMd, Text1, []),
    assertion(sub_string(Text1, _, _, _, "### tiny group")),
    % only the other group now: the tiny group's section stays, the other
    % group (run now, nothing there) gets its section of 'not run' rows
    with_output_to(string(_),
                   ablation_run(File, [only(other), tables_only(true), table_dir(D)])),
    read_file_to_string(AllMd, Text2, []),
    assertion(sub_string(Text2, _, _, _, "### tiny group")),
    assertion(sub_string(Text2, _, _, _, "| config5 | 2 |")),
    assertion(sub_string(Text2, _, _, _, "### other group")),
    once(sub_string(Text2, TinyAt, _, _, "### tiny group")),
    once(sub_string(Text2, OtherAt, _, _, "### other group")),
    assertion(TinyAt < OtherAt).    % in the definitions' order

test(unknown_group, [setup(fresh_dir(D)), cleanup(remove_dir(D)),
                     error(existence_error(ablation_group, nope), _)]) :-
    write_definitions(D, File),
    ablation_run(File, [only(nope), tables_only(true), table_dir(D)]).

:- end_tests(ablation).
