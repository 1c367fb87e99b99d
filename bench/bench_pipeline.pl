/*  ./plocrl bench pipeline [--embedded | --full] [--trials N] [--nodes N] [--noise N]
                            [--threads N] [--report-jobs K] [--out DIR]

    The same experiment (folder-based split, configuration 5) two ways,
    side by side, with wall time, CPU time and peak memory (VmHWM):

      lazy    plocrl's way, in this process: library(plocrl/experiment)
              computes the features lazily (cached), the engine runs
              in-process on a thread pool. Measured cold (empty disk and
              memory caches) and warm (a second run, caches full).
      report  the report's way (8.5.1, Listings 1 and 2): first one child
              process exports every feature of every scene to features.b
              (cold: a fresh disk cache), then one fresh swipl per trial
              and class loads the spec with features.b and the job's
              example files, induces and tests; --threads children at a
              time. With --report-jobs K only the first K jobs run this
              way and the total is extrapolated (said so in the output).

    Both use the same split and example files (those the lazy cold run
    wrote), so their confusion matrices must agree job for job; the bench
    checks that. The peak memory of a child is its own VmHWM, read from
    /proc/self/status before it halts; that of the lazy way is this
    process's VmHWM after the lazy runs (before any child starts).

    Default: the full uw-objects data (../shared/data/uw-objects, every
    5th frame, 6 classes, 10 trials); --embedded: data/uw-objects (208
    frames) with 3 trials. Engine settings default to the demo's (noise
    10, nodes 1000) so that both ways finish; --full takes the report's
    (noise 10, nodes 10000: the earlier experiment, uw_config5; best with
    --report-jobs, as a report-way job takes minutes). The tables of the
    lazy run are in OUT/lazy_cold. Writes OUT/bench_pipeline.md.
*/
:- initialization(main, main).
:- use_module(library(process), [process_create/3, process_wait/2]).
:- use_module(library(filesex), [directory_file_path/3, make_directory_path/1,
                                 delete_directory_and_contents/1]).
:- use_module(library(readutil), [read_file_to_string/3, read_line_to_string/2]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(thread), [concurrent/3]).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/experiment)).
:- use_module(library(plocrl/results), [results_load/2, write_file_atomically/2]).
:- use_module(library(plocrl/dataset), [resolve_path/3]).
:- use_module(library(plocrl/metrics), [format_table/4, multiclass_accuracy/3]).
:- use_module(library(plocrl/progress), [progress_start/3, progress_step/2, progress_print/3, progress_finish/1]).
:- use_module(library(plocrl/cli), [cli_options/4]).

opt_type(embedded, embedded, boolean).
opt_type(full, full, boolean).
opt_type(trials, trials, integer).
opt_type(nodes, nodes, integer).
opt_type(noise, noise, number).
opt_type(threads, threads, integer).
opt_type(report_jobs, report_jobs, integer).
opt_type(out, out, atom).
opt_type(spec, spec, atom).
opt_type(child_timeout, child_timeout, integer).
opt_type(quiet, quiet, boolean).

opt_help(help(usage), " [--embedded | --full] [--trials N] [--nodes N] [--noise N] [options]").
opt_help(quiet, "no progress bars (they show only on a terminal; the steps are always printed)").

opt_help(embedded, "the embedded data (data/uw-objects, 208 frames), 3 trials: quick").
opt_help(full, "the report's settings (nodes 10000, noise 10) on the full data: the report's experiment").
opt_help(trials, "trials of the folder-based split (default 10, embedded 3)").
opt_help(nodes, "engine nodes (default 1000, --full 10000)").
opt_help(noise, "engine noise (default 10)").
opt_help(threads, "threads of the lazy way, parallel children of the report's way (default: cores)").
opt_help(report_jobs, "run only the first K jobs the report's way and extrapolate").
opt_help(out, "working folder (default out/bench_pipeline[_embedded]); emptied first").
opt_help(spec, "spec (default config5)").
opt_help(child_timeout, "seconds a job child may run (default 900); a killed child makes the report's time a lower bound").

main(Argv) :-
    cli_options('bench pipeline', Argv, _, Opts),
    catch(bench(Opts), E, ( print_message(error, E), halt(2) )).

bench(Opts) :-
    option(embedded(Emb), Opts, false),
    (   Emb == true
    ->  DS = uw_objects_embedded, DefTrials = 3, DefOut = 'out/bench_pipeline_embedded'
    ;   DS = uw_objects, DefTrials = 10, DefOut = 'out/bench_pipeline'
    ),
    option(trials(NT), Opts, DefTrials),
    (   option(full(true), Opts) -> DefNodes = 10000 ; DefNodes = 1000 ),
    option(nodes(Nodes), Opts, DefNodes),
    option(noise(Noise), Opts, 10),
    option(spec(Spec), Opts, config5),
    current_prolog_flag(cpu_count, Cores),
    option(threads(Threads), Opts, Cores),
    option(out(Out0), Opts, DefOut),
    resolve_out(Out0, Out),
    catch(delete_directory_and_contents(Out), _, true),
    make_directory_path(Out),
    Base = [ dataset(DS), scene_options([min_region_base(10)]), spec(Spec),
             split(folder), trials(NT), seed(1), settings([noise=Noise, nodes=Nodes]) ],
    format("bench pipeline: ~w, ~w trials, ~w, noise ~w, nodes ~w, ~w threads~n",
           [DS, NT, Spec, Noise, Nodes, Threads]),
    (   option(quiet(true), Opts) -> QOs = [quiet(true)] ; QOs = [] ),
    append([threads(Threads), verbose(false)], QOs, RunOs),
    format("1/4 lazy, cold (empty caches): segment, compute features, learn and test~n"),
    flush_output,
    % lazy, cold: fresh disk cache, empty memory cache
    directory_file_path(Out, 'cache_lazy', CacheLazy),
    plocrl_set_cache_dir(CacheLazy),
    plocrl_flush_cache,
    directory_file_path(Out, lazy_cold, ColdDir),
    timed(experiment_run(experiment(lazy, [out(ColdDir)|Base]), RunOs,
                         report(_, ColdResults, _, F1, ColdTiming)), ColdWall, ColdCpu),
    assertion_ok(F1),
    % lazy, warm: the same process, caches full, a new results folder
    format("2/4 lazy, warm (caches full): learn and test again~n"), flush_output,
    directory_file_path(Out, lazy_warm, WarmDir),
    timed(experiment_run(experiment(lazy, [out(WarmDir)|Base]), RunOs,
                         report(_, WarmResults, _, F2, _)), WarmWall, WarmCpu),
    assertion_ok(F2),
    vm_hwm_kb(LazyHWM),
    length(ColdResults, NJobs),
    LazyM is LazyHWM // 1024,
    format("lazy cold ~2f s, warm ~2f s, peak ~w MiB, ~w jobs~n",
           [ColdWall, WarmWall, LazyM, NJobs]),
    % the report's way
    directory_file_path(Out, report, RDir),
    make_directory_path(RDir),
    directory_file_path(RDir, 'features.b', FeaturesB),
    directory_file_path(ColdDir, 'scenes.pl', Manifest),
    directory_file_path(Out, 'cache_report', CacheReport),
    format("3/4 the report's way: export every feature to features.b (one swipl)~n"), flush_output,
    export_child(Manifest, FeaturesB, CacheReport, ExportWall, ExportHWM),
    size_file(FeaturesB, FBSize),
    ExportM is ExportHWM // 1024,
    format("report: features.b (~1f MB) exported in ~2f s, peak ~w MiB~n",
           [FBSize / 1.0e6, ExportWall, ExportM]),
    spec_path(Spec, SpecFile),
    directory_file_path(RDir, 'train.b', TrainB),
    report_spec(SpecFile, FeaturesB, TrainB),
    findall(job(T, C), member(result(T, C, _), ColdResults), Jobs0),
    (   option(report_jobs(K), Opts), K < NJobs
    ->  length(Jobs, K), append(Jobs, _, Jobs0)
    ;   Jobs = Jobs0
    ),
    length(Jobs, NR),
    option(child_timeout(CT), Opts, 900),
    findall(child_job(TrainB, ColdDir, J, [noise=Noise, nodes=Nodes], CT, R),
            member(J, Jobs), Children),
    format("4/4 the report's way: ~w jobs, one swipl each (~w at a time)~n", [NR, Threads]),
    flush_output,
    progress_start(NR, [label('report jobs')|QOs], Bar),
    maplist(stepped_goal(Bar), Children, Goals),
    timed(concurrent(Threads, Goals, []), ChildWall0, _),
    progress_finish(Bar),
    findall(R, member(child_job(_, _, _, _, _, R), Children), ChildResults),
    include([R]>>(R = timeout(_)), ChildResults, TimedOut),
    length(TimedOut, NTO),
    (   NTO > 0
    ->  format(atom(TOText), '; ~w children killed at the ~w s timeout: the time is a lower bound', [NTO, CT])
    ;   TOText = ''
    ),
    (   NR < NJobs
    ->  ChildWall is ChildWall0 * NJobs / NR, Extra = ' (extrapolated from the jobs run)'
    ;   ChildWall = ChildWall0, Extra = ''
    ),
    ReportWall is ExportWall + ChildWall,
    findall(H, member(child(_, _, _, _, _, _, _, H), ChildResults), Hs),
    max_list([0|Hs], ChildHWM0),
    ChildHWM is max(ChildHWM0, ExportHWM),
    aggregate_all(sum(L), member(child(_, _, _, _, _, L, _, _), ChildResults), LoadSum),
    aggregate_all(sum(L), member(child(_, _, _, _, _, _, L, _), ChildResults), LearnSum),
    agreement(ColdResults, Jobs, ChildResults, Agree, Disagree),
    Ratio is ReportWall / ColdWall,
    RatioWarm is ReportWall / WarmWall,
    multiclass_accuracy(ColdResults, _, pm(MA, _)),
    multiclass_accuracy(WarmResults, _, pm(MW, _)),
    memberchk(segmentation(Seg), ColdTiming), memberchk(features(Feat), ColdTiming),
    memberchk(job_learn(JL), ColdTiming),
    Header = ['Way', 'Wall (s)', 'CPU (s)', 'Peak memory (MiB)', 'Notes'],
    format(atom(N1), 'segmentation ~2f s, features ~2f s, jobs (engine, serialised) ~2f s; multi-class accuracy ~2f%',
           [Seg, Feat, JL, MA * 100]),
    format(atom(N2), 'memory caches warm; multi-class accuracy ~2f%', [MW * 100]),
    format(atom(N3), 'export ~2f s (~1f MB features.b), ~w children~w: load ~2f s and induce+test ~2f s summed (finished children); ~w of ~w jobs agree~w',
           [ExportWall, FBSize / 1.0e6, NR, Extra, LoadSum, LearnSum, Agree, NR, TOText]),
    LazyMiB is LazyHWM / 1024, ChildMiB is ChildHWM / 1024,
    Rows = [ ['plocrl lazy, cold', ColdWall, ColdCpu, LazyMiB, N1],
             ['plocrl lazy, warm', WarmWall, WarmCpu, LazyMiB, N2],
             ['report (features.b + a swipl per job)', ReportWall, '-', ChildMiB, N3] ],
    nl, format_table(user_output, markdown, Header, Rows),
    format("~nratio report / lazy cold: ~2f, report / lazy warm: ~2f~n", [Ratio, RatioWarm]),
    (   Disagree == [] -> true
    ;   format("jobs where the two ways differ: ~q~n", [Disagree])
    ),
    directory_file_path(Out, 'bench_pipeline.md', MD),
    write_file_atomically(MD, write_md(f(DS, NT, Spec, Noise, Nodes, Threads),
                                       Header, Rows, Ratio, RatioWarm)),
    format("written: ~w~n", [MD]).

write_md(f(DS, NT, Spec, Noise, Nodes, Threads), Header, Rows, Ratio, RatioWarm, S) :-
    format(S, "bench pipeline: ~w, ~w trials, ~w, noise ~w, nodes ~w, ~w threads~n~n",
           [DS, NT, Spec, Noise, Nodes, Threads]),
    format_table(S, markdown, Header, Rows),
    format(S, "~nratio report / lazy cold: ~2f, report / lazy warm: ~2f~n", [Ratio, RatioWarm]).

assertion_ok([]) :- !.
assertion_ok(F) :- throw(error(domain_error(no_failed_jobs, F), _)).

resolve_out(O, Out) :-
    (   is_absolute_file_name(O) -> Out = O ; resolve_path(project(O), '.', Out) ).

spec_path(S, F) :-
    (   file_name_extension(_, b, S) -> absolute_file_name(S, F)
    ;   atomic_list_concat(['specs/', S, '.b'], Rel), resolve_path(project(Rel), '.', F)
    ).

timed(Goal, Wall, Cpu) :-
    get_time(T0), statistics(process_cputime, C0),
    once(Goal),
    get_time(T1), statistics(process_cputime, C1),
    Wall is T1 - T0, Cpu is C1 - C0.

vm_hwm_kb(KB) :- vm_hwm_kb(self, KB).

vm_hwm_kb(Pid, KB) :-
    format(atom(F), '/proc/~w/status', [Pid]),
    read_file_to_string(F, S, []),
    split_string(S, "\n", "", Lines),
    member(L, Lines),
    string_concat("VmHWM:", Rest, L), !,
    split_string(Rest, " \t", " \t", Parts),
    include([P]>>(P \== ""), Parts, [N|_]),
    number_string(KB, N).

%   The spec as the report used it: its declarations with the features as
%   facts (features.b consulted into the problem) instead of library(plocrl).
report_spec(SpecFile, FeaturesB, TrainB) :-
    read_file_to_string(SpecFile, Text, []),
    split_string(Text, "\n", "", Lines),
    exclude([L]>>sub_string(L, _, _, _, "library(plocrl)"), Lines, Kept),
    atomic_list_concat(Kept, '\n', Body),
    % A closure, not a lambda: the lambda compiled at load time did not
    % share Body and FeaturesB and wrote fresh variables.
    write_file_atomically(TrainB, write_train_b(Body, FeaturesB)).

write_train_b(Body, FeaturesB, S) :-
    format(S, "~w~n:- consult(~q).~n", [Body, FeaturesB]).

swipl_exe(Exe) :-
    absolute_file_name(path(swipl), Exe, [access(execute)]).

lib_dirs(PrologDir, AlephDir, ForeignDir) :-
    absolute_file_name(library(plocrl), PF, [file_type(prolog), access(read)]),
    file_directory_name(PF, PrologDir),
    absolute_file_name(library(aleph), AF, [file_type(prolog), access(read)]),
    file_directory_name(AF, AlephDir),
    absolute_file_name(foreign(plocrl4pl), FF, [file_type(executable), access(read)]),
    file_directory_name(FF, ForeignDir).

%   Child 1: segment every scene and export all features, cold (its own
%   fresh disk cache folder), printing its wall time and VmHWM.
export_child(Manifest, FeaturesB, CacheDir, Wall, HWM) :-
    swipl_exe(Exe),
    lib_dirs(PD, _, FD),
    format(atom(Goal),
           'use_module(library(plocrl)), plocrl_set_cache_dir(~q), get_time(T0), load_scene_manifest(~q), findall(I, scene_registered(I, _, _), Is), export_features(Is, ~q), get_time(T1), W is T1 - T0, read_file_to_string(\'/proc/self/status\', S, []), sub_string(S, B, _, _, "VmHWM:"), sub_string(S, B, 40, _, H0), split_string(H0, "\\n", "", [H1|_]), split_string(H1, " \\t", " \\t", Ps), exclude(==(""), Ps, [_, K|_]), format("~~q.~~n", [export(W, K)])',
           [CacheDir, Manifest, FeaturesB]),
    format(atom(PF), 'foreign=~w', [FD]),
    format(atom(PL), 'library=~w', [PD]),
    process_create(Exe, ['-q', '-p', PF, '-p', PL, '-g', Goal, '-t', 'halt'],
                   [stdout(pipe(Out)), process(Pid)]),
    read_term(Out, T, []),
    close(Out),
    process_wait(Pid, Status),
    (   T = export(Wall, KS), Status == exit(0)
    ->  number_string(HWM, KS)
    ;   throw(error(domain_error(export_child_result, T-Status), _))
    ).

%   Child per job: a fresh swipl with only the engine, reading train.b
%   (which consults features.b) and the job's files written by the lazy run.
child_job(TrainB, ColdDir, job(T, C), Settings, Timeout, Result) :-
    swipl_exe(Swipl),
    absolute_file_name(path(timeout), Exe, [access(execute)]),
    lib_dirs(_, AD, _),
    format(atom(JD), '~w/trial_~w/~w', [ColdDir, T, C]),
    format(atom(FF), '~w/~w.f', [JD, C]),
    format(atom(NF), '~w/~w.n', [JD, C]),
    format(atom(TF), '~w/test.f', [JD]),
    format(atom(TNF), '~w/test.n', [JD]),
    format(atom(Goal),
           'use_module(library(aleph)), get_time(T0), read_all(~q, ~q, ~q), get_time(T1), aleph_induce([verbose=0|~q], Th), test(~q, noshow, TP, NP), test(~q, noshow, FP, NN), get_time(T2), length(Th, NR), FN is NP - TP, TN is NN - FP, L is T1 - T0, I is T2 - T1, read_file_to_string(\'/proc/self/status\', S, []), sub_string(S, B, _, _, "VmHWM:"), sub_string(S, B, 40, _, H0), split_string(H0, "\\n", "", [H1|_]), split_string(H1, " \\t", " \\t", Ps), exclude(==(""), Ps, [_, K|_]), format("~~q.~~n", [child(TP, FP, FN, TN, NR, L, I, K)])',
           [TrainB, FF, NF, Settings, TF, TNF]),
    format(atom(PA), 'library=~w', [AD]),
    process_create(Exe, [Timeout, Swipl, '-q', '-p', PA, '-g', Goal, '-t', 'halt'],
                   [stdout(pipe(Out)), stderr(null), process(Pid)]),
    read_child_term(Out, Term),
    close(Out),
    process_wait(Pid, Status),
    (   Term = child(TP, FP, FN, TN, _NR, Load, Learn, KS), Status == exit(0)
    ->  number_string(HWM, KS),
        Result = child(job(T, C), TP, FP, FN, TN, Load, Learn, HWM)
    ;   Status == exit(124)
    ->  Result = timeout(job(T, C))
    ;   throw(error(domain_error(child_result(T, C), Term-Status), _))
    ).

%   A child job, then one step of the progress bar. A named predicate,
%   not a lambda: the goal must share the job's result variable, and the
%   bar must stay the bar.
stepped_goal(Bar, G, stepped(Bar, G)).

stepped(Bar, G) :-
    call(G),
    G = child_job(_, _, job(T, C), _, _, _),
    format(atom(Note), 'trial ~w ~w', [T, C]),
    % a line per job as well: the bar shows only on a terminal
    progress_print(Bar, "  ~w done~n", [Note]),
    progress_step(Bar, Note).

% The engine may print before the result line: take the child(...) term.
read_child_term(S, T) :-
    read_line_to_string(S, L),
    (   L == end_of_file
    ->  T = none
    ;   string_concat("child(", _, L), term_string(T0, L), T0 = child(_, _, _, _, _, _, _, _)
    ->  T = T0
    ;   read_child_term(S, T)
    ).

%   Agree: jobs whose child finished with the lazy run's confusion matrix;
%   Disagree: finished with another one.
agreement(Results, Jobs, ChildResults, Agree, Disagree) :-
    findall(J-Same,
            ( member(J, Jobs), J = job(T, C),
              memberchk(child(J, TP, FP, FN, TN, _, _, _), ChildResults),
              memberchk(result(T, C, Ps), Results),
              (   memberchk(tp(TP), Ps), memberchk(fp(FP), Ps),
                  memberchk(fn(FN), Ps), memberchk(tn(TN), Ps)
              ->  Same = true
              ;   Same = false
              ) ),
            Pairs),
    findall(J, member(J-false, Pairs), Disagree),
    aggregate_all(count, member(_-true, Pairs), Agree).
