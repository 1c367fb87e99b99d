:- module(plocrl_ablation,
          [ ablation_groups/2,          % +File, -Groups
            ablation_run/2,             % +File, +Options
            ablation_selected/3,        % +File, +Options, -Groups
            ablation_variant_missing/2, % +Experiment, -Why
            ablation_baseline/4,        % +File, +Baseline, +RunOptions, -Results
            ablation_baseline_run/4,    % +Experiment, +Out, +RunOptions, -Results
            ablation_true_accuracy/4,   % +Name, +Out, +Results, -Accuracy
            ablation_rows/3,            % +File, +Group, -Rows
            ablation_tables/3,          % +Title, +Rows, -Tables
            write_ablation_tables/3     % +Dir, +Groups, +GroupRows
          ]).
:- autoload(library(error), [must_be/2, domain_error/2, existence_error/2]).
:- autoload(library(lists), [member/2, append/3, append/2, sum_list/2, nth1/3, numlist/3, reverse/2]).
:- autoload(library(csv), [csv_write_stream/3]).
:- autoload(library(apply), [maplist/3, include/3, exclude/3, foldl/4, foldl/5]).
:- autoload(library(option), [option/2, option/3]).
:- autoload(library(aggregate), [aggregate_all/3]).
% loaded before the clauses are compiled, so that lambdas are expanded
% at compile time and share their free variables with the clause
:- use_module(library(yall)).
:- autoload(library(plocrl/experiment),
            [ experiment_definition/3, experiment_run/3, experiment_prepare/3,
              experiment_out_dir/2, spec_libraries/2, import_spec_libraries/1 ]).
:- autoload(library(plocrl/dataset), [resolve_path/3]).
:- autoload(library(plocrl/results), [results_load/2, write_file_atomically/2]).
:- autoload(library(plocrl/metrics),
            [ multiclass_accuracy/3, class_summary/3, overall_summary/2,
              write_table/4, format_table/4 ]).
:- autoload(library(plocrl/experiment_baseline), [experiment_baseline/4]).

/** <module> The ablation: every lever alone and all together, in one table

The ablation is a file of experiment definitions (experiments/ablation.pl)
with, per group (uw, osd), a fact

    ablation(Group, Title, [Label-ExperimentName, ...], baseline(Out, Experiment)).

ablation_run/2 runs every variant that is not complete yet (each an
ordinary, resumable experiment of library(plocrl/experiment)), the
non-relational baseline on the dataset, examples and split of Experiment
(library(plocrl/baseline) for frames, library(plocrl/object_baseline) for
objects of labelled scenes), then collects the finished results into one
table per group. A variant whose spec file is not there yet, or that
needs a library not there yet, is skipped with a note and shows as
"not run"; a variant that fails is reported and the others go on.

Per variant the table gives the multi-class accuracy of the report (7.2:
sum of TP over the test positives, each class's theory alone), the true
multi-class accuracy of one decision per test example where
library(plocrl/decision) gives it (the baseline's single prediction per
example is one), per-class precision and recall, the number of rules per
theory and the learning time (CPU seconds of the engine, the inner
validation included). Tables: Dir/Group.md and Dir/Group.csv (per class:
Dir/Group_classes.csv), and Dir/ablation.md with every group, the section
the experiment report links to.

Experiment scaffolding, not library(plocrl): load it as
`use_module(plocrl_experiments(ablation))` once
library(plocrl/experiments_path) (which declares that path) is loaded;
`./plocrl ablation` runs it
(experiments/ablation_run.pl).
*/

%!  ablation_groups(+File, -Groups) is det.
%
%   The ablation/4 terms of File (read, not consulted), in file order.
%   @error existence_error(source_sink, File)
ablation_groups(File, Groups) :-
    (   exists_file(File) -> true ; existence_error(source_sink, File) ),
    read_file_to_terms(File, Terms, []),
    include([T]>>( T = ablation(G, Ti, Vs, B), atom(G), atomic(Ti), is_list(Vs),
                   B = baseline(_, _) ), Terms, Groups).

%!  ablation_run(+File, +Options) is det.
%
%   Options: only(Groups) (a group name or a list; default all),
%   tables_only(true) (run nothing, collect what is there), table_dir(D)
%   (default out/ablation of the checkout), and the run options of
%   experiment_run/3 (threads(N), quiet(B), verbose(B), max_jobs(N),
%   precompute(B)).
ablation_run(File, Options) :-
    ablation_groups(File, Groups0),
    ablation_selected(File, Options, Groups),
    include([O]>>( O =.. [K, _], memberchk(K, [threads, quiet, verbose, max_jobs, precompute]) ),
            Options, RunOs),
    (   option(tables_only(true), Options)
    ->  true
    ;   forall(member(A, Groups), run_group(File, A, RunOs))
    ),
    % the tables hold every group with results, not only the groups run
    % now: --only osd leaves the uw section of ablation.md as it was
    findall(G-Rows, ( member(ablation(G, _, _, _), Groups0),
                      ablation_rows(File, G, Rows),
                      (   memberchk(ablation(G, _, _, _), Groups) -> true
                      ;   member(row(_, _, _, _, Rs), Rows), Rs \== []
                      ->  true
                      ) ), GRs),
    option(table_dir(TD0), Options, project('out/ablation')),
    resolve_path(TD0, '.', TD),
    make_directory_path(TD),
    write_ablation_tables(TD, Groups0, GRs),
    format("ablation tables: ~w/ablation.md~n", [TD]).

%!  ablation_selected(+File, +Options, -Groups) is det.
%
%   The ablation/4 terms of File that Options' only(Groups) names (all
%   without it), in file order.
%   @error existence_error(ablation_group, G) for a group File lacks.
ablation_selected(File, Options, Groups) :-
    ablation_groups(File, Groups0),
    (   option(only(Only0), Options)
    ->  ( is_list(Only0) -> Only = Only0 ; Only = [Only0] ),
        include(group_in(Only), Groups0, Groups),
        forall(member(G, Only),
               ( memberchk(ablation(G, _, _, _), Groups0) -> true
               ; existence_error(ablation_group, G) ))
    ;   Groups = Groups0
    ).

%!  ablation_variant_missing(+Experiment, -Why) is semidet.
%
%   True when the variant cannot run yet (its spec file or a library it
%   needs is not there), Why saying what is missing.
ablation_variant_missing(Exp, Why) :-
    missing_input(Exp, Why).

run_group(File, ablation(G, Title, Variants, Baseline), RunOs) :-
    format("~n=== ablation ~w: ~w ===~n", [G, Title]),
    % the baseline first: it takes seconds and every row is read beside it
    catch(( ablation_baseline(File, Baseline, RunOs, Rs), length(Rs, N),
            format("baseline: ~w results~n", [N]) ),
          E, ( print_message(error, E), format("baseline FAILED~n") )),
    forall(member(Label-Name, Variants), run_variant(File, Label, Name, RunOs)).

run_variant(File, Label, Name, RunOs) :-
    experiment_definition(File, Name, Exp),
    (   missing_input(Exp, Why)
    ->  format("~w (~w): not run, ~w~n", [Label, Name, Why])
    ;   format("~n--- ~w (~w) ---~n", [Label, Name]),
        catch(( experiment_run(Exp, RunOs, report(Out, Results, Done, Failed, _)),
                length(Results, NR), length(Done, ND), length(Failed, NF),
                format("~w: ~w results (~w new, ~w failed) in ~w~n", [Name, NR, ND, NF, Out]) ),
              E, ( print_message(error, E), format("~w FAILED~n", [Name]) ))
    ).

%   A variant that needs what is not there yet: its spec file, or the
%   support library for background(drop).
missing_input(experiment(_, Os), Why) :-
    option(spec(S), Os, config5),
    (   atom(S), \+ sub_atom(S, _, _, _, '/'), \+ file_name_extension(_, b, S)
    ->  atomic_list_concat(['specs/', S, '.b'], Rel), resolve_path(project(Rel), '.', F)
    ;   resolve_path(S, '.', F)
    ),
    \+ exists_file(F), !,
    format(atom(Why), 'its spec ~w is not there yet', [F]).
missing_input(experiment(_, Os), 'library(plocrl/support) is not there yet') :-
    option(background(drop), Os),
    \+ exists_source(library(plocrl/support)), !.
missing_input(experiment(_, Os), Why) :-
    spec_path(Os, Spec),
    spec_libraries(Spec, Libs0),
    (   option(background(drop), Os) -> Libs = [library(plocrl/support)|Libs0] ; Libs = Libs0 ),
    member(Lib, Libs),
    library_missing(Lib, Missing), !,
    format(atom(Why), '~q is not ready: ~q', [Lib, Missing]).

spec_path(Os, F) :-
    option(spec(S), Os, config5),
    (   atom(S), \+ sub_atom(S, _, _, _, '/'), \+ file_name_extension(_, b, S)
    ->  atomic_list_concat(['specs/', S, '.b'], Rel), resolve_path(project(Rel), '.', F)
    ;   resolve_path(S, '.', F)
    ).

%   A lever's library calls foreign predicates (Module_native:Name(...));
%   a variant run with a foreign library built before the lever's C++
%   landed would learn with those literals silently failing, so it waits.
%   library_missing(+Lib, -Missing) is true when the library is not there
%   (Missing = no_file), does not load (load_error(E)) or calls an
%   undefined foreign predicate (Missing = Module:Name).
library_missing(Lib, Missing) :-
    (   absolute_file_name(Lib, F, [file_type(prolog), access(read), file_errors(fail)])
    ->  (   catch(( use_module(F, []), Loaded = true ), E, Loaded = load_error(E)),
            Loaded \== true
        ->  Missing = Loaded
        ;   read_file_to_string(F, Text, []),
            findall(M:N, native_call(Text, M, N), Calls0),
            sort(Calls0, Calls),
            member(M:N, Calls), \+ foreign_defined(M, N), !,
            Missing = M:N
        )
    ;   Missing = no_file
    ).

%   Foreign predicates may be registered in `system` (visible from M):
%   any arity will do.
foreign_defined(M, N) :-
    between(0, 10, A), functor(H, N, A),
    predicate_property(M:H, defined), !.

native_call(Text, M, N) :-
    sub_string(Text, B, _, A, "_native:"),
    sub_string(Text, 0, B, _, Before),
    string_codes(Before, BCs), reverse(BCs, RBCs),
    take_ident(RBCs, RMCs), RMCs \== [],
    reverse(RMCs, MCs), atom_codes(M0, MCs), atom_concat(M0, '_native', M),
    sub_string(Text, _, A, 0, After),
    string_codes(After, ACs), take_ident(ACs, NCs), NCs \== [],
    atom_codes(N, NCs).

take_ident([C|Cs], [C|Is]) :- code_type(C, csym), !, take_ident(Cs, Is).
take_ident(_, []).

%!  ablation_baseline(+File, +Baseline, +RunOptions, -Results) is det.
%
%   Baseline is baseline(Out, Experiment). Runs the baseline once on the
%   scenes, examples and split Experiment's preparation gives (the same
%   split file), saves each result in Out and a done.pl marker; later
%   calls load them (library(plocrl/experiment_baseline)).
ablation_baseline(File, baseline(Out0, Name), RunOs, Results) :-
    project_path(Out0, Out),
    experiment_definition(File, Name, Exp),
    ablation_baseline_run(Exp, Out, RunOs, Results).

%!  ablation_baseline_run(+Experiment, +Out, +RunOptions, -Results) is det.
%
%   As ablation_baseline/4 for an experiment term and an absolute folder.
%   A folder done before is only loaded (its experiment not prepared again).
ablation_baseline_run(Exp, Out, RunOs, Results) :-
    directory_file_path(Out, 'done.pl', Done),
    (   exists_file(Done)
    ->  results_load(Out, Results)
    ;   experiment_prepare(Exp, [precompute(false)|RunOs], Prep),
        experiment_baseline(Prep, Out, RunOs, Results)
    ).

                 /*******************************
                 *             ROWS             *
                 *******************************/

%!  ablation_rows(+File, +Group, -Rows) is det.
%
%   One row(Label, Name, Out, Status, Results) per variant of Group, then one
%   for the baseline (Name `baseline`); Status is done(N) (N results) or
%   not_run. Only complete trials (a result for every class) are kept.
ablation_rows(File, G, Rows) :-
    ablation_groups(File, Groups),
    (   memberchk(ablation(G, _, Variants, baseline(BOut, _)), Groups) -> true
    ;   existence_error(ablation_group, G)
    ),
    findall(Label-Name-Out-Rs,
            ( member(Label-Name, Variants),
              experiment_definition(File, Name, Exp),
              experiment_out_dir(Exp, Out),
              results_load(Out, Rs) ),
            Loaded),
    project_path(BOut, BDir),
    results_load(BDir, BRs0),
    % a trial counts when every class of the group has its result there
    % (a run stopped mid-trial would weigh the classes done so far)
    findall(C, ( member(_-_-_-Rs, [x-x-x-BRs0|Loaded]), member(result(_, C, _), Rs) ), Cs0),
    sort(Cs0, Classes), length(Classes, NC),
    findall(row(Label, Name, Out, Status, Rs),
            ( member(Label-Name-Out-Rs0, Loaded),
              complete_trials(Rs0, NC, Rs),
              status(Rs, Status) ),
            VRows),
    complete_trials(BRs0, NC, BRs),
    status(BRs, BS),
    append(VRows, [row('non-relational baseline (SVM)', baseline, BDir, BS, BRs)], Rows).

complete_trials(Rs, NC, Complete) :-
    findall(T, member(result(T, _, _), Rs), Ts0), sort(Ts0, Ts),
    findall(T, ( member(T, Ts), aggregate_all(count, member(result(T, _, _), Rs), NC) ), Full),
    include(result_in_trials(Full), Rs, Complete).

%   A relative folder is relative to the checkout.
project_path(P, Abs) :-
    (   is_absolute_file_name(P) -> Abs = P ; resolve_path(project(P), '.', Abs) ).

status([], not_run) :- !.
status(Rs, done(N)) :- length(Rs, N).

%!  ablation_tables(+Title, +Rows, -Tables) is det.
%
%   Tables is [summary-table(H, Rs), classes-table(H, Rs)] for
%   write_table/4 and format_table/4.
ablation_tables(_Title, Rows, [summary-table(H1, R1), classes-table(H2, R2)]) :-
    H1 = ['Variant', 'Complete trials', 'Multi-class accuracy, report 7.2 (%)',
          'True multi-class accuracy (%)', 'Rules per theory', 'Learning CPU per job (s)',
          'Learning CPU, all jobs (s)', 'First variant on the same trials, report 7.2 (%)',
          'Inner validation score, training splits only (%)'],
    (   Rows = [row(_, _, _, _, FirstRs)|_] -> true ; FirstRs = [] ),
    maplist(summary_row(FirstRs), Rows, R1),
    findall(C, ( member(row(_, _, _, _, Rs), Rows), member(result(_, C, _), Rs) ), Cs0),
    sort(Cs0, Classes),
    findall(H, ( member(C, Classes),
                 ( format(atom(H), '~w precision (%)', [C])
                 ; format(atom(H), '~w recall (%)', [C]) ) ), CH),
    H2 = ['Variant'|CH],
    maplist(class_row(Classes), Rows, R2).

summary_row(_, row(Label, _, _, not_run, _), [Label, 'not run', '-', '-', '-', '-', '-', '-', '-']) :- !.
summary_row(FirstRs, row(Label, Name, Out, done(N), Rs), [Label, NT, MA, TA, Rules, PerJob, Total, Same, Val]) :-
    same_trials(FirstRs, Rs, Same),
    validation_cell(Rs, Val),
    findall(T, member(result(T, _, _), Rs), Ts0), sort(Ts0, Ts), length(Ts, NT),
    multiclass_accuracy(Rs, _, pm(M, S)),
    MA = pm(M100, S100), M100 is M * 100, S100 is S * 100,
    true_accuracy(Name, Out, Rs, TA),
    (   Name == baseline
    ->  Rules = '-',
        % the baseline's time is per trial, repeated in each class's result
        findall(T-L, ( member(result(T, _, Ps), Rs), memberchk(learn_time(L), Ps) ), TL0),
        sort(TL0, TL),
        aggregate_all(sum(L), member(_-L, TL), Tot),
        Total = Tot, PerJob is Tot / N
    ;   overall_summary(Rs, Sum), memberchk(rules-Rules, Sum),
        aggregate_all(sum(C), ( member(result(_, _, Ps), Rs), job_cpu(Ps, C) ), Tot),
        Total = Tot, PerJob is Tot / N
    ).

%   A variant stopped before its last trial is compared with the first
%   variant (configuration 5) on the trials it has.
same_trials(FirstRs, Rs, Same) :-
    findall(T, member(result(T, _, _), Rs), Ts0), sort(Ts0, Ts),
    include(result_in_trials(Ts), FirstRs, Sub0),
    (   Sub0 == [] -> Same = '-'
    ;   multiclass_accuracy(Sub0, _, pm(M, S)), M1 is M * 100, S1 is S * 100,
        Same = pm(M1, S1)
    ).

result_in_trials(Ts, result(T, _, _)) :- memberchk(T, Ts).

%   The mean over the jobs of the chosen candidate's inner validation
%   score (balanced accuracy on held-out training PDIS): a figure of the
%   training splits only, by which configurations can be compared.
validation_cell(Rs, Cell) :-
    findall(S, ( member(result(_, _, Ps), Rs),
                 memberchk(settings(C), Ps), memberchk(validation(Vs), Ps),
                 memberchk(C-score(S, _), Vs) ),
            Ss),
    (   Ss == [] -> Cell = '-'
    ;   length(Ss, N), sum_list(Ss, Sum), M is Sum / N,
        findall(D, ( member(X, Ss), D is (X - M) ** 2 ), Ds), sum_list(Ds, SD),
        Sd is sqrt(SD / N), M1 is M * 100, Sd1 is Sd * 100, Cell = pm(M1, Sd1)
    ).

job_cpu(Ps, C) :-
    (   memberchk(cpu_time(C0), Ps) -> true ; C0 = 0 ),
    (   memberchk(validation_cpu(V), Ps) -> true ; V = 0 ),
    C is C0 + V.

%!  ablation_true_accuracy(+Name, +Out, +Results, -Accuracy) is det.
%
%   The true multi-class accuracy pm(Mean, Sd) in percent of the results
%   of folder Out (Name `baseline` for the baseline's), `-` when the
%   decision cannot be made.
ablation_true_accuracy(Name, Out, Rs, TA) :-
    true_accuracy(Name, Out, Rs, TA).

%   One decision per test example: the baseline's own single prediction;
%   for the learner, library(plocrl/decision)'s default rule (best
%   training Laplace among the firing clauses, else the nearest clause).
true_accuracy(baseline, _, Rs, pm(M, S)) :- !,
    multiclass_accuracy(Rs, _, pm(M0, S0)),
    M is M0 * 100, S is S0 * 100.
true_accuracy(_, Out, Rs, TA) :-
    % the theory's lever literals must prove where the decision proves them
    directory_file_path(Out, 'experiment.pl', MF),
    (   catch(read_file_to_terms(MF, [Meaning], []), _, fail),
        arg(2, Meaning, Spec), exists_file(Spec)
    ->  import_spec_libraries(Spec)
    ;   true
    ),
    (   exists_source(library(plocrl/decision)),
        catch(( use_module(library(plocrl/decision), []),
                plocrl_decision:decision_default_rule(Rule),
                plocrl_decision:results_decisions(Out, Rs, [threads(2)], Ds),
                plocrl_decision:decisions_decided(Ds, Rule, Dd),
                plocrl_metrics:decision_accuracy(Dd, _, pm(M0, S0)) ),
              E, ( print_message(warning, E), fail ))
    ->  M is M0 * 100, S is S0 * 100, TA = pm(M, S)
    ;   TA = '-'
    ).

class_row(Classes, row(Label, _, _, not_run, _), [Label|Cells]) :- !,
    findall('-', ( member(_, Classes), member(_, [p, r]) ), Cells).
class_row(Classes, row(Label, _, _, done(_), Rs), [Label|Cells]) :-
    findall(Cell,
            ( member(C, Classes),
              (   memberchk(result(_, C, _), Rs)
              ->  class_summary(Rs, C, Sum),
                  member(K, [precision, recall]),
                  memberchk(K-pm(M, S), Sum),
                  M1 is M * 100, S1 is S * 100, Cell = pm(M1, S1)
              ;   member(_, [p, r]), Cell = '-'
              ) ),
            Cells).

                 /*******************************
                 *            WRITING           *
                 *******************************/

%!  write_ablation_tables(+Dir, +Groups, +GroupRows) is det.
%
%   Writes Dir/G.md, Dir/G.csv and Dir/G_classes.csv per group G of
%   GroupRows (a list G-Rows), and Dir/ablation.md with every group.
write_ablation_tables(Dir, Groups, GRs) :-
    forall(member(G-Rows, GRs),
           ( memberchk(ablation(G, Title, _, _), Groups),
             ablation_tables(Title, Rows, [summary-table(H1, R1), classes-table(H2, R2)]),
             format(atom(MD), '~w/~w.md', [Dir, G]),
             format(atom(CSV), '~w/~w.csv', [Dir, G]),
             format(atom(CCSV), '~w/~w_classes.csv', [Dir, G]),
             write_file_atomically(MD, group_markdown_to(Title, H1, R1, H2, R2)),
             write_csv(CSV, H1, R1),
             write_csv(CCSV, H2, R2) )),
    directory_file_path(Dir, 'ablation.md', All),
    write_file_atomically(All, all_markdown_to(Groups, GRs)).

%   CSV: a column holding a mean±sd anywhere is two columns (mean, sd);
%   a row without a figure there ('-', not run) gets two empty cells.
write_csv(File, Header, Rows) :-
    length(Header, N),
    numlist(1, N, Is),
    maplist(pm_column(Rows), Is, Kinds),
    foldl(csv_head, Header, Kinds, HCells, []),
    HRow =.. [row|HCells],
    findall(Row, ( member(R, Rows), foldl(csv_cell, R, Kinds, Cells, []), Row =.. [row|Cells] ),
            CRows),
    write_file_atomically(File, write_csv_rows([HRow|CRows])).

pm_column(Rows, I, Kind) :-
    (   member(R, Rows), nth1(I, R, pm(_, _)) -> Kind = pm ; Kind = plain ).

csv_head(H, pm, [M, SD|T], T) :- !,
    format(atom(M), '~w mean', [H]), format(atom(SD), '~w sd', [H]).
csv_head(H, plain, [H|T], T).

csv_cell(pm(M, S), pm, [MR, SR|T], T) :- !, round6(M, MR), round6(S, SR).
csv_cell(_, pm, ['', ''|T], T) :- !.
csv_cell(X, plain, [Y|T], T) :- ( float(X) -> round6(X, Y) ; Y = X ).

round6(X, Y) :- Y is round(X * 1.0e6) / 1.0e6.

write_csv_rows(Rows, S) :- csv_write_stream(S, Rows, []).

% Writers and tests as named predicates, not lambdas with outer variables
% (those are lost when library(yall) is loaded before this file compiles).
group_in(Only, ablation(G, _, _, _)) :- memberchk(G, Only).
group_markdown_to(Title, H1, R1, H2, R2, S) :- group_markdown(S, Title, H1, R1, H2, R2).
all_markdown_to(Groups, GRs, S) :- all_markdown(S, Groups, GRs).

group_markdown(S, Title, H1, R1, H2, R2) :-
    format(S, '### ~w~n~n', [Title]),
    format_table(S, markdown, H1, R1),
    format(S, '~nPer class, weighted mean and deviation over the trials:~n~n', []),
    format_table(S, markdown, H2, R2).

all_markdown(S, Groups, GRs) :-
    format(S, '## Ablation~n~n', []),
    format(S, 'Each lever alone on top of configuration 5, then all together, beside the non-relational baseline on the same splits (experiments/ablation.pl says what each variant is and how its settings were fixed). Accuracies in percent, mean±sd over the trials weighted by the test positives (multi-class) or test set size (per class); learning time in CPU seconds of the engine, the inner validation included.~n~n', []),
    forall(( member(G-Rows, GRs), memberchk(ablation(G, Title, _, _), Groups) ),
           ( ablation_tables(Title, Rows, [summary-table(H1, R1), classes-table(H2, R2)]),
             group_markdown(S, Title, H1, R1, H2, R2),
             nl(S) )).
