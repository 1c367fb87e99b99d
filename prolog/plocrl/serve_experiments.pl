:- module(plocrl_serve_experiments,
          [ experiment_runs/1,          % -Runs
            run_status/2                % +Relative, -Status
          ]).
:- autoload(library(lists), [member/2, append/3, max_list/2]).
:- autoload(library(apply), [maplist/3]).
:- autoload(library(readutil), [read_file_to_string/3]).
:- use_module(library(http/http_dispatch), [http_handler/3, http_reply_file/3]).
:- use_module(library(http/http_parameters), [http_parameters/2]).
:- use_module(library(http/http_json), [reply_json_dict/1, http_read_json_dict/2]).
:- use_module(library(http/html_write)).
:- use_module(library(plocrl/results), [results_load/2]).
:- use_module(library(plocrl/metrics), [class_summary/3, multiclass_accuracy/3]).
:- use_module(library(plocrl/report), [write_report/2, bar_chart_svg/4, experiment_name/2, read_meaning/2]).
:- use_module(library(plocrl/serve_safety)).
:- use_module(library(plocrl/serve_layout)).

/** <module> The workbench's experiments

A run is a folder under the out folder (at most four levels down) that
holds an experiment.pl, as library(plocrl/experiment) writes it.

  - /experiments: every run with its dataset, spec, settings, the jobs
    done of the jobs planned, the mean multi-class accuracy of its
    results and the date of its newest result; a form picks two runs to
    compare.
  - /run?run=REL: a run's live view (web/run.js polls /api/run): the
    jobs done of those planned (trials x classes of its split.pl) and
    each job's counts; the link to its report, and a button that writes
    it (POST /api/report).
  - /files/out/REL: the files of the out folder, for a run's report.html
    and its pictures (report_files/), under the rules of
    library(plocrl/serve_safety).
  - /compare?a=REL&b=REL: two runs side by side: per class accuracy,
    precision and recall (means over the trials, as Table 7.2), the bars
    of both, the multi-class accuracy, the tables the runner wrote
    (table_7_2.md, table_7_3.md, multiclass.md, decision_summary.md) and
    the rules of each class in each trial.
*/

:- http_handler(root(experiments), plocrl_serve_safety:guarded(read, plocrl_serve_experiments:runs_page), []).
:- http_handler(root(run), plocrl_serve_safety:guarded(read, plocrl_serve_experiments:run_page), []).
:- http_handler(root(api/run), plocrl_serve_safety:guarded(read, plocrl_serve_experiments:run_api), []).
:- http_handler(root(api/report), plocrl_serve_safety:guarded(write, plocrl_serve_experiments:report_api),
                [method(post)]).
:- http_handler(root(compare), plocrl_serve_safety:guarded(read, plocrl_serve_experiments:compare_page), []).
:- http_handler(root(files), plocrl_serve_safety:guarded(read, plocrl_serve_experiments:out_file),
                [prefix]).

%!  experiment_runs(-Runs) is det.
%
%   The runs under the out folder, as paths relative to it, sorted.

experiment_runs(Runs) :-
    serve_config(out, Out),
    findall(Rel, run_under(Out, '', 0, Rel), Runs0),
    sort(Runs0, Runs).

run_under(Dir, Rel, _, Rel) :-
    directory_file_path(Dir, 'experiment.pl', F),
    exists_file(F).
run_under(Dir, Rel, Depth, Run) :-
    Depth < 4,
    directory_files(Dir, Es),
    member(E, Es),
    \+ sub_atom(E, 0, _, _, '.'),
    \+ sub_atom(E, 0, _, _, trial_),
    E \== report_files,
    directory_file_path(Dir, E, Sub),
    exists_directory(Sub),
    \+ read_link(Sub, _, _),
    ( Rel == '' -> Rel1 = E ; atomic_list_concat([Rel, E], '/', Rel1) ),
    D1 is Depth + 1,
    run_under(Sub, Rel1, D1, Run).

run_dir(Rel, Dir) :-
    safe_path(out, Rel, Dir),
    directory_file_path(Dir, 'experiment.pl', F),
    (   exists_file(F) -> true ; serve_fail(404, "not an experiment folder") ).

%!  run_status(+Relative, -Status) is det.
%
%   Status is a dict: name, dataset, spec, settings, done (results),
%   planned (trials x classes, or null when the split is not written
%   yet), accuracy (mean multi-class accuracy, or null), date (of the
%   newest result, ISO 8601, or null), report (its URL or null) and jobs
%   (one dict a result: trial, class, tp, fp, fn, tn, learn_time).

run_status(Rel, Status) :-
    run_dir(Rel, Dir),
    run_stamp(Dir, Stamp),
    (   status_cache(Rel, Stamp, Status0)
    ->  Status = Status0
    ;   run_status_(Rel, Dir, Status),
        retractall(status_cache(Rel, _, _)),
        assertz(status_cache(Rel, Stamp, Status))
    ).

% A run's status is read again only when its results, split or report
% change: a page of many runs reads each run's results once.
:- dynamic status_cache/3.

run_stamp(Dir, stamp(N, Newest, Split, Report)) :-
    findall(T, ( result_file_(Dir, RF), time_file(RF, T) ), Ts),
    length(Ts, N),
    max_list([0|Ts], Newest),
    directory_file_path(Dir, 'split.pl', SF),
    ( exists_file(SF) -> time_file(SF, Split) ; Split = none ),
    directory_file_path(Dir, 'report.html', RP),
    ( exists_file(RP) -> time_file(RP, Report) ; Report = none ).

result_file_(Dir, RF) :-
    directory_files(Dir, Es), member(E, Es), sub_atom(E, 0, _, _, trial_),
    directory_file_path(Dir, E, TD), exists_directory(TD),
    directory_files(TD, Fs), member(R, Fs), file_name_extension(_, result, R),
    directory_file_path(TD, R, RF).

run_status_(Rel, Dir, Status) :-
    meaning(Dir, Dataset, Spec, Settings, Trials),
    run_name(Dir, Name),
    results_load(Dir, Results),
    length(Results, Done),
    planned(Dir, Trials, Planned),
    (   Results \== [], catch(multiclass_accuracy(Results, _, pm(Acc, _)), _, fail)
    ->  true
    ;   Acc = null
    ),
    newest_result(Dir, Date),
    directory_file_path(Dir, 'report.html', Page),
    (   exists_file(Page) -> format(atom(Report), '/files/out/~w/report.html', [Rel]) ; Report = null ),
    maplist(job_json, Results, Jobs),
    Status = _{ run: Rel, name: Name, dataset: Dataset, spec: Spec, settings: Settings,
                done: Done, planned: Planned, accuracy: Acc, date: Date,
                report: Report, jobs: Jobs }.

meaning(Dir, Dataset, Spec, Settings, Trials) :-
    read_meaning(Dir, M),
    (   compound(M), compound_name_arguments(M, meaning, [D, S, _Split, NT, _Seed, _NegP, _Sh, Set|_])
    ->  ( D = dataset(DN, _) -> true ; DN = D ),
        format(string(Dataset), "~w", [DN]),
        ( atom(S) -> file_base_name(S, Spec0) ; Spec0 = S ),
        format(string(Spec), "~w", [Spec0]),
        format(string(Settings), "~W", [Set, [quoted(true), max_depth(12)]]),
        Trials = NT
    ;   Dataset = "?", Spec = "?", Settings = "?", Trials = null
    ).

run_name(Dir, Name) :-
    experiment_name(Dir, N),
    atom_string(N, Name).

% trials x the classes of the split (written before the jobs run).
planned(Dir, Trials, Planned) :-
    directory_file_path(Dir, 'split.pl', F),
    (   integer(Trials), exists_file(F),
        catch(read_file_to_terms(F, Ts, []), _, fail),
        aggregate_all(count, member(class_pdis(_, _), Ts), NC), NC > 0
    ->  Planned is Trials * NC
    ;   Planned = null
    ).

newest_result(Dir, Date) :-
    findall(T, ( result_file_(Dir, RF), time_file(RF, T) ), Ts),
    (   Ts == []
    ->  Date = null
    ;   max_list(Ts, Max),
        format_time(string(Date), '%FT%T', Max)
    ).

job_json(result(T, C, Ps), _{trial: T, class: C, tp: TP, fp: FP, fn: FN, tn: TN, learn_time: LT}) :-
    prop(tp, Ps, TP), prop(fp, Ps, FP), prop(fn, Ps, FN), prop(tn, Ps, TN),
    prop(learn_time, Ps, LT).

prop(K, Ps, V) :-
    P =.. [K, V0],
    (   memberchk(P, Ps), number(V0) -> V = V0 ; V = null ).

                 /*******************************
                 *            PAGES             *
                 *******************************/

runs_page(_Request) :-
    experiment_runs(Runs),
    findall(S, ( member(R, Runs), catch(run_status(R, S), _, fail) ), Ss),
    findall(tr([ td(input([type(radio), name(a), value(R)])),
                 td(input([type(radio), name(b), value(R)])),
                 td(\serve_link('/run', [run=R], R)), td(N), td(D), td(Sp), td(code(Set)),
                 td([Done, ' / ', Pl]), td(Acc), td(Date), td(Rep) ]),
            ( member(S, Ss),
              _{run: R, name: N, dataset: D, spec: Sp, settings: Set, done: Done,
                planned: Pl0, accuracy: A, date: Date0, report: Report} :< S,
              ( Pl0 == null -> Pl = '?' ; Pl = Pl0 ),
              ( A == null -> Acc = '' ; format(atom(Acc), '~1f %', [A * 100]) ),
              ( Date0 == null -> Date = '' ; Date = Date0 ),
              ( Report == null -> Rep = '' ; Rep = a(href(Report), report) ) ),
            Rows),
    length(Ss, NR),
    serve_page('Experiments',
               [ p(['Runs under ', code(\out_dir), ': ', NR]),
                 form([action('/compare'), method(get)],
                      [ table(class(runs),
                              [ tr([th('A'), th('B'), th(run), th(name), th(dataset), th(spec),
                                    th(settings), th('jobs done'), th('multi-class accuracy'),
                                    th('newest result'), th('')]) | Rows ]),
                        p(button(type(submit), 'Compare A and B')) ])
               ], []).

out_dir --> { serve_config(out, Out) }, html(Out).

run_page(Request) :-
    http_parameters(Request, [run(Rel, [atom])]),
    run_status(Rel, S),
    serve_page(['Run ', S.name],
               [ div([id(run), 'data-run'(Rel)],
                     [ p([ 'dataset ', code(S.dataset), ', spec ', code(S.spec),
                           ', settings ', code(S.settings) ]),
                       p([id(progress)], ''),
                       progress([id(bar), max(1), value(0)], []),
                       p([ span(id(report), ''), ' ',
                           button(id('write-report'), 'Write the report') ]),
                       p([id(status), class(status)], ''),
                       table([id(jobs), class(runs)], [])
                     ])
               ],
               ['run.js']).

run_api(Request) :-
    http_parameters(Request, [run(Rel, [atom])]),
    run_status(Rel, S),
    reply_json_dict(S).

report_api(Request) :-
    http_read_json_dict(Request, D),
    (   is_dict(D), get_dict(run, D, R0), ( string(R0) ; atom(R0) )
    ->  atom_string(Rel, R0)
    ;   serve_fail(400, "give {\"run\": RELATIVE PATH}")
    ),
    run_dir(Rel, Dir),
    results_load(Dir, Rs),
    (   Rs == [] -> serve_fail(400, "the run has no results yet") ; true ),
    with_mutex(plocrl_serve_report, write_report(Dir, [])),
    format(atom(Url), '/files/out/~w/report.html', [Rel]),
    reply_json_dict(_{report: Url}).

% /files/ROOT/PATH: a file of a served folder.
out_file(Request) :-
    memberchk(path_info(Info), Request),
    (   atomic_list_concat(['', Root|Parts], '/', Info), Parts \== []
    ->  atomic_list_concat(Parts, '/', Rel)
    ;   serve_fail(404, "no such file")
    ),
    safe_path(Root, Rel, File),
    (   exists_file(File) -> true ; serve_fail(404, "not a file") ),
    http_reply_file(File, [unsafe(true), cache(false)], Request).

                 /*******************************
                 *           COMPARE            *
                 *******************************/

compare_page(Request) :-
    http_parameters(Request, [a(A, [atom]), b(B, [atom])]),
    run_dir(A, DA), run_dir(B, DB),
    run_status(A, SA), run_status(B, SB),
    results_load(DA, RA), results_load(DB, RB),
    classes(RA, CA), classes(RB, CB),
    append(CA, CB, C0), sort(C0, Classes),
    findall(Row, ( member(C, Classes), class_row(C, RA, RB, Row) ), Rows),
    findall(C-[MA-SdA, MB-SdB],
            ( member(C, Classes), measure(RA, C, accuracy, MA, SdA), measure(RB, C, accuracy, MB, SdB) ),
            Groups),
    (   Groups == []
    ->  Svg = ''
    ;   bar_chart_svg(Groups, [A, B], [max(100), unit('%')], Svg)
    ),
    serve_page('Two runs side by side',
               [ table(class(runs),
                       [ tr([th(''), th(['A: ', A]), th(['B: ', B])]),
                         \status_row(name, SA, SB), \status_row(dataset, SA, SB),
                         \status_row(spec, SA, SB), \status_row(settings, SA, SB),
                         \status_row(done, SA, SB), \accuracy_row(SA, SB), \status_row(date, SA, SB),
                         tr([td(report), td(\report_link(SA)), td(\report_link(SB))]) ]),
                 h2('Per class: accuracy, precision, recall (mean over trials, %)'),
                 table(class(runs),
                       [ tr([th(class), th('A acc'), th('B acc'), th('A prec'), th('B prec'),
                             th('A rec'), th('B rec')]) | Rows ]),
                 h2('Accuracy per class'),
                 div(class(chart), \[Svg]),
                 \run_tables(DA, DB),
                 h2('Rules'),
                 \rules(Classes, RA, RB)
               ], []).

% The tables the runner wrote (Markdown), side by side, when either has them.
run_tables(DA, DB) -->
    { findall(T, ( member(T, ['table_7_2.md', 'table_7_3.md', 'multiclass.md', 'decision_summary.md']),
                   ( directory_file_path(DA, T, F) ; directory_file_path(DB, T, F) ),
                   exists_file(F) ), Ts0),
      sort(Ts0, Ts) },
    run_tables_(Ts, DA, DB).

run_tables_([], _, _) --> [].
run_tables_([T|Ts], DA, DB) -->
    { table_text(DA, T, TA), table_text(DB, T, TB) },
    html([ h2(['The run''s ', code(T)]),
           div(class(pair), [ div(pre(TA)), div(pre(TB)) ]) ]),
    run_tables_(Ts, DA, DB).

table_text(Dir, T, Text) :-
    directory_file_path(Dir, T, F),
    (   exists_file(F) -> read_file_to_string(F, Text, []) ; Text = "(not written)" ).

classes(Results, Classes) :-
    findall(C, member(result(_, C, _), Results), Cs),
    sort(Cs, Classes).

measure(Results, C, M, Mean, Sd) :-
    (   catch(class_summary(Results, C, Summary), _, fail),
        memberchk(M-pm(Mean0, Sd0), Summary)
    ->  Mean is Mean0 * 100, Sd is Sd0 * 100
    ;   Mean = 0, Sd = 0
    ).

class_row(C, RA, RB, tr([td(C)|Cells])) :-
    findall(td(class(num), T),
            ( member(M, [accuracy, precision, recall]), member(R, [RA, RB]),
              (   catch(class_summary(R, C, S), _, fail), memberchk(M-pm(V, _), S)
              ->  format(atom(T), '~1f', [V * 100])
              ;   T = '-'
              ) ),
            Cells).

status_row(Key, SA, SB) -->
    { get_dict(Key, SA, VA), get_dict(Key, SB, VB) },
    html(tr([td(Key), td(code(VA)), td(code(VB))])).

accuracy_row(SA, SB) -->
    { maplist(accuracy_text, [SA, SB], [TA, TB]) },
    html(tr([td('multi-class accuracy'), td(TA), td(TB)])).

accuracy_text(S, T) :-
    get_dict(accuracy, S, A),
    (   A == null -> T = '-' ; format(atom(T), '~1f %', [A * 100]) ).

report_link(S) -->
    (   { S.report == null } -> html('not written') ; html(a(href(S.report), report)) ).

rules([], _, _) --> [].
rules([C|Cs], RA, RB) -->
    html(details([open], [ summary(C),
                           div(class(pair), [ div(\class_rules(C, RA)), div(\class_rules(C, RB)) ]) ])),
    rules(Cs, RA, RB).

class_rules(C, Results) -->
    { findall(T-Texts,
              ( member(result(T, C, Ps), Results),
                ( memberchk(theory(Cl), Ps) -> true ; Cl = [] ),
                maplist(clause_text, Cl, Texts) ),
              TRs) },
    (   { TRs == [] } -> html(p('no results'))
    ;   html(\trial_rules(TRs))
    ).

trial_rules([]) --> [].
trial_rules([T-Texts|Rest]) -->
    { findall(li(code(X)), member(X, Texts), Items) },
    html([h4(['trial ', T]), ul(Items)]),
    trial_rules(Rest).

clause_text(Clause, Text) :-
    copy_term(Clause, C),
    numbervars(C, 0, _),
    format(string(Text), "~W", [C, [quoted(true), numbervars(true), spacing(next_argument), portray(true)]]).
