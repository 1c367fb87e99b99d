:- module(plocrl_protocol,
          [ protocol_definitions/2,     % +File, -Protocols
            protocol_rotations/3,       % +Classes, +Options, -Rotations
            protocol_choose/3,          % +Scores, +Margin, -Chosen
            protocol_pooled/4,          % +Rows, +Margin, -Means, -Chosen
            protocol_run/2,             % +File, +Options
            protocol_rows/3             % +File, +Protocol, -Rows
          ]).
:- autoload(library(error), [must_be/2, existence_error/2, domain_error/2]).
:- autoload(library(lists), [member/2, append/3, nth1/3, max_member/2, sum_list/2]).
:- autoload(library(apply), [maplist/3, include/3, foldl/4]).
:- autoload(library(option), [option/2, option/3, select_option/3, merge_options/3]).
:- autoload(library(aggregate), [aggregate_all/3]).
:- autoload(library(plocrl/experiment),
            [ experiment_definition/3, experiment_run/3, experiment_dataset/2 ]).
:- autoload(library(plocrl/dataset), [dataset_classes/2, resolve_path/3]).
:- autoload(library(plocrl/split), [seeded_shuffle/3]).
:- autoload(library(plocrl/results), [results_load/2, write_file_atomically/2]).
:- autoload(plocrl_experiments(ablation),
            [ ablation_baseline_run/4, ablation_true_accuracy/4 ]).
:- autoload(library(plocrl/metrics), [format_table/4]).
% loaded before the clauses are compiled, so that lambdas are expanded
% at compile time and share their free variables with the clause
:- use_module(library(yall)).

/** <module> The leave-classes-out development protocol

A protocol (experiments/protocol.pl, experiments/PROTOCOL.md) chooses the
product's configuration among a fixed list of candidate experiments by a
rule that never sees the classes it is evaluated on:

    protocol(Name, [ definitions(File), candidates([Label-Experiment, ...]),
                     rotations(K), seed(S), margin(Points), out(Dir) ]).

For rotation R = 1..K the dataset's classes (sorted) are shuffled with
seed S + R; the first half, rounded up, are the development classes, the
rest the held-out ones. Every candidate runs on the development classes
alone; the best mean true multi-class accuracy there is chosen, an
earlier candidate within Margin points of it winning (protocol_choose/3).
The chosen one then runs on the held-out classes beside the SVM baseline
on the same splits (the baseline also runs on the development classes).
The product's configuration is chosen by the same rule on each
candidate's development accuracy averaged over all rotations
(protocol_pooled/4): a mean weighs every rotation's margin, where a vote
of per-rotation winners would not.
Each run is an ordinary resumable experiment in
Dir/rotation_R/{dev,held}/Experiment; the candidates' datasets must be
the same dataset.

Experiment scaffolding, not library(plocrl): load it as
`use_module(plocrl_experiments(protocol))` once
library(plocrl/experiments_path) (which declares that path) is loaded;
`./plocrl protocol` runs it
(experiments/protocol_run.pl).
*/

%!  protocol_definitions(+File, -Protocols) is det.
%
%   The protocol/2 terms of File (read, not consulted).
protocol_definitions(File, Ps) :-
    (   exists_file(File) -> true ; existence_error(source_sink, File) ),
    read_file_to_terms(File, Terms, []),
    include([T]>>( T = protocol(N, Os), atom(N), is_list(Os) ), Terms, Ps).

%!  protocol_rotations(+Classes, +Options, -Rotations) is det.
%
%   Rotations is a list rotation(R, Dev, Held) for R = 1..rotations(K)
%   (default 3), Dev the first half (rounded up) of Classes shuffled with
%   seed(S) + R (default S 1000), each sorted.
%   @error domain_error(protocol_classes, Classes) for fewer than 4 (each
%   half needs two classes for a multi-class run).
protocol_rotations(Classes0, Os, Rotations) :-
    sort(Classes0, Classes),
    length(Classes, N),
    (   N >= 4 -> true ; domain_error(protocol_classes, Classes) ),
    option(rotations(K), Os, 3),
    option(seed(S), Os, 1000),
    must_be(positive_integer, K),
    NDev is (N + 1) // 2,
    findall(rotation(R, Dev, Held),
            ( between(1, K, R),
              Seed is S + R,
              seeded_shuffle(Seed, Classes, Sh),
              length(Dev0, NDev), append(Dev0, Held0, Sh),
              sort(Dev0, Dev), sort(Held0, Held) ),
            Rotations).

%!  protocol_choose(+Scores, +Margin, -Chosen) is semidet.
%
%   Scores lists Name-Accuracy in candidate order (Accuracy a number or
%   `-` for a candidate without a figure). Chosen is the first candidate
%   whose accuracy is within Margin of the best. Fails when none has one.
protocol_choose(Scores, Margin, Chosen) :-
    findall(A, ( member(_-A, Scores), number(A) ), As),
    max_member(Best, As),
    member(Chosen-A, Scores), number(A), A >= Best - Margin, !.

%!  protocol_pooled(+Rows, +Margin, -Means, -Chosen) is semidet.
%
%   Means lists, in candidate order, Name-Mean for the mean development
%   accuracy of each candidate over the rotations of Rows (protocol_rows/3)
%   where it has a figure (`-` where it has none). A candidate missing in
%   some rotation competes only when it has a figure in every one, so that
%   no mean is taken over easier rotations alone. Chosen is the
%   protocol_choose/3 of Means. Fails when no candidate has a figure in
%   every rotation.
protocol_pooled(Rows, Margin, Means, Chosen) :-
    Rows = [row(_, _, _, Scores1, _, _, _, _, _)|_],
    findall(C-Mean,
            ( member(C-_, Scores1),
              findall(A, ( member(row(_, _, _, Sc, _, _, _, _, _), Rows),
                           memberchk(C-A, Sc) ), As),
              (   forall(member(A, As), number(A)), As \== []
              ->  sum_list(As, Sum), length(As, N), Mean is Sum / N
              ;   Mean = '-'
              ) ),
            Means),
    protocol_choose(Means, Margin, Chosen).

%!  protocol_run(+File, +Options) is det.
%
%   Runs every protocol of File (only(Names) for some), each rotation's
%   candidates on its development classes, the chosen one and the
%   baseline on its held-out classes, then writes the tables
%   (Dir/protocol.md, Dir/protocol.csv; Dir is table_dir(D), default
%   out/protocol). Run options as experiment_run/3's.
protocol_run(File, Options) :-
    protocol_definitions(File, Ps0),
    (   option(only(Only0), Options)
    ->  ( is_list(Only0) -> Only = Only0 ; Only = [Only0] ),
        include([protocol(N, _)]>>memberchk(N, Only), Ps0, Ps)
    ;   Ps = Ps0
    ),
    include([O]>>( O =.. [K, _], memberchk(K, [threads, quiet, verbose]) ), Options, RunOs),
    forall(member(P, Ps), run_protocol(P, RunOs)),
    option(table_dir(TD0), Options, project('out/protocol')),
    resolve_path(TD0, '.', TD),
    make_directory_path(TD),
    findall(N-Margin-Rows,
            ( member(protocol(N, POs), Ps),
              option(margin(Margin), POs, 1.0),
              protocol_rows(File, N, Rows) ),
            NRs),
    directory_file_path(TD, 'protocol.md', MD),
    write_file_atomically(MD, protocol_markdown(NRs)),
    format("protocol tables: ~w~n", [MD]).

run_protocol(protocol(Name, Os), RunOs) :-
    protocol_setup(Os, Defs, Cands, Rotations, Margin),
    format("~n=== protocol ~w ===~n", [Name]),
    forall(member(Rot, Rotations),
           run_rotation(Os, Defs, Cands, Margin, Rot, RunOs)),
    findall(row(R, D, H, Sc, -, -, -, -, -),
            ( member(rotation(R, D, H), Rotations),
              dev_scores(Os, Defs, R, D, Cands, Sc) ),
            Rows),
    (   protocol_pooled(Rows, Margin, Means, Chosen)
    ->  format("protocol ~w: chosen ~w (mean development scores ~w)~n", [Name, Chosen, Means])
    ;   format("protocol ~w: no candidate has a figure in every rotation~n", [Name])
    ).

protocol_setup(Os, Defs, Cands, Rotations, Margin) :-
    option(definitions(D0), Os),
    resolve_path(project(D0), '.', Defs),
    option(candidates(Cands), Os),
    must_be(list, Cands),
    option(margin(Margin), Os, 1.0),
    Cands = [_-First|_],
    experiment_definition(Defs, First, experiment(_, EOs)),
    experiment_dataset(EOs, Dataset),
    dataset_classes(Dataset, Classes),
    protocol_rotations(Classes, Os, Rotations).

run_rotation(Os, Defs, Cands, Margin, rotation(R, Dev, Held), RunOs) :-
    format("~n--- rotation ~w: development ~w, held out ~w ---~n", [R, Dev, Held]),
    forall(member(_-C, Cands), run_on(Os, Defs, R, dev, Dev, C, RunOs, _)),
    run_baseline_on(Os, Defs, R, dev, Dev, Cands, RunOs),
    dev_scores(Os, Defs, R, Dev, Cands, Scores),
    (   protocol_choose(Scores, Margin, Chosen)
    ->  format("rotation ~w: chosen ~w (development scores ~w)~n", [R, Chosen, Scores]),
        run_on(Os, Defs, R, held, Held, Chosen, RunOs, _),
        run_baseline_on(Os, Defs, R, held, Held, Cands, RunOs)
    ;   format("rotation ~w: no candidate has a figure on the development classes~n", [R])
    ).

%   The candidate experiment restricted to Classes, in its own folder.
restricted(Os, Defs, R, Part, Classes, Cand, experiment(Name, EOs)) :-
    experiment_definition(Defs, Cand, experiment(_, EOs0)),
    option(dataset_options(DO0), EOs0, []),
    merge_options([classes(Classes)], DO0, DO),
    select_option(out(_), EOs0, EOs1, none),
    exclude_key(dataset_options, EOs1, EOs2),
    rotation_dir(Os, R, Part, Cand, Out),
    append(EOs2, [dataset_options(DO), out(Out)], EOs),
    format(atom(Name), '~w_r~w_~w', [Cand, R, Part]).

exclude_key(K, Os0, Os) :-
    include([O]>>( \+ functor(O, K, 1) ), Os0, Os).

rotation_dir(Os, R, Part, Cand, Dir) :-
    option(out(Out0), Os),
    resolve_path(project(Out0), '.', Out),
    format(atom(Dir), '~w/rotation_~w/~w/~w', [Out, R, Part, Cand]).

run_on(Os, Defs, R, Part, Classes, Cand, RunOs, Out) :-
    restricted(Os, Defs, R, Part, Classes, Cand, Exp),
    Exp = experiment(_, EOs), option(out(Out), EOs),
    format("~w on ~w (~w): ", [Cand, Part, Out]),
    catch(( experiment_run(Exp, [verbose(false)|RunOs], report(_, Rs, _, Failed, _)),
            length(Rs, NR), length(Failed, NF),
            format("~w results, ~w failed~n", [NR, NF]) ),
          E, ( print_message(error, E), format("FAILED~n") )).

%   The SVM baseline on the splits of the first candidate restricted to
%   the same classes (every candidate shares the dataset and the seed, so
%   the split, made again in the baseline's own folder, is the same).
run_baseline_on(Os, Defs, R, Part, Classes, [_-First|_], RunOs) :-
    restricted(Os, Defs, R, Part, Classes, First, experiment(Name, EOs0)),
    rotation_dir(Os, R, Part, baseline, BOut),
    select_option(out(_), EOs0, EOs1),
    Exp = experiment(Name, [out(BOut)|EOs1]),
    catch(( ablation_baseline_run(Exp, BOut, RunOs, BRs), length(BRs, N),
            format("baseline on ~w: ~w results~n", [Part, N]) ),
          E, ( print_message(error, E), format("baseline FAILED~n") )).

dev_scores(Os, Defs, R, Dev, Cands, Scores) :-
    findall(C-A,
            ( member(_-C, Cands),
              restricted(Os, Defs, R, dev, Dev, C, experiment(_, EOs)),
              option(out(Out), EOs),
              accuracy_of(C, Out, A) ),
            Scores).

%   The mean true multi-class accuracy (percent) of a run's folder, `-`
%   without results.
accuracy_of(Name, Out, A) :-
    results_load(Out, Rs),
    (   Rs == [] -> A = '-'
    ;   ablation_true_accuracy(Name, Out, Rs, TA),
        ( TA = pm(M, _) -> A = M ; A = '-' )
    ).

                 /*******************************
                 *            TABLES            *
                 *******************************/

%!  protocol_rows(+File, +Protocol, -Rows) is det.
%
%   One row per rotation: row(R, Dev, Held, Scores, Chosen, ChosenDev,
%   ChosenHeld, BaselineDev, BaselineHeld), accuracies in percent or `-`.
protocol_rows(File, Name, Rows) :-
    protocol_definitions(File, Ps),
    (   memberchk(protocol(Name, Os), Ps) -> true ; existence_error(protocol, Name) ),
    protocol_setup(Os, Defs, Cands, Rotations, Margin),
    findall(row(R, Dev, Held, Scores, Chosen, CD, CH, BD, BH),
            ( member(rotation(R, Dev, Held), Rotations),
              dev_scores(Os, Defs, R, Dev, Cands, Scores),
              (   protocol_choose(Scores, Margin, Chosen) -> true ; Chosen = '-' ),
              (   memberchk(Chosen-CD0, Scores) -> CD = CD0 ; CD = '-' ),
              held_accuracy(Os, Defs, R, Held, Chosen, CH),
              rotation_dir(Os, R, dev, baseline, BDO), accuracy_of(baseline, BDO, BD),
              rotation_dir(Os, R, held, baseline, BHO), accuracy_of(baseline, BHO, BH) ),
            Rows).

held_accuracy(_, _, _, _, '-', '-') :- !.
held_accuracy(Os, Defs, R, Held, Chosen, A) :-
    restricted(Os, Defs, R, held, Held, Chosen, experiment(_, EOs)),
    option(out(Out), EOs),
    accuracy_of(Chosen, Out, A).

protocol_markdown(NRs, S) :-
    format(S, '## Leave-classes-out protocol~n~n', []),
    format(S, 'True multi-class accuracy in percent (mean over 10 trials of the folder split). The candidate is chosen on the development classes (experiments/PROTOCOL.md); the held-out classes took no part in the choice.~n~n', []),
    forall(member(N-Margin-Rows, NRs),
           ( format(S, '### ~w~n~n', [N]),
             Header = ['Rotation', 'Development classes', 'Held-out classes',
                       'Development scores', 'Chosen', 'Chosen, development',
                       'Baseline, development', 'Chosen, held out', 'Baseline, held out'],
             maplist(markdown_row, Rows, TRows),
             format_table(S, markdown, Header, TRows),
             nl(S),
             pooled_markdown(S, Margin, Rows) )).

%   The product's choice: every candidate's mean development accuracy
%   over the rotations, and the one the rule takes.
pooled_markdown(S, Margin, Rows) :-
    (   Rows \== [], protocol_pooled(Rows, Margin, Means, Chosen)
    ->  length(Rows, K),
        format(S, 'Mean development accuracy over all rotations (~w): ', [K]),
        findall(A, ( member(C-X, Means), fmt(X, FX), format(atom(A), '~w ~w', [C, FX]) ), As),
        atomic_list_concat(As, '; ', AA),
        format(S, '~w. Chosen: **~w**.~n~n', [AA, Chosen])
    ;   true
    ).

markdown_row(row(R, Dev, Held, Scores, Chosen, CD, CH, BD, BH),
             [R, DevA, HeldA, ScA, Chosen, CD1, BD1, CH1, BH1]) :-
    atomic_list_concat(Dev, ', ', DevA),
    atomic_list_concat(Held, ', ', HeldA),
    findall(A, ( member(C-X, Scores), fmt(X, FX), format(atom(A), '~w ~w', [C, FX]) ), As),
    atomic_list_concat(As, '; ', ScA),
    maplist(fmt, [CD, CH, BD, BH], [CD1, CH1, BD1, BH1]).

fmt(X, A) :- ( number(X) -> format(atom(A), '~2f', [X]) ; A = X ).
