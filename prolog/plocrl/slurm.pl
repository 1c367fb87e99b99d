:- module(plocrl_slurm,
          [ slurm_argv/4,               % +Argv, -Rest, -TaskArgv, -SlurmOptions
            slurm_submit/2,             % +Run, +SlurmOptions
            slurm_run_slice/2,          % +Run, +Slice
            slurm_run_jobs/2,           % +Run, -Jobs
            slurm_slices/3,             % +Jobs, +Count, -Slices
            slurm_status/2,             % +Dir, -Status
            print_slurm_status/2,       % +Stream, +Status
            slurm_option/3,             % ?Name, ?Key, ?Type
            slurm_option_meta/2,        % ?Key, ?Meta
            slurm_option_help/2         % ?Key, ?Help
          ]).
:- autoload(library(error), [must_be/2, domain_error/2, existence_error/2]).
:- autoload(library(lists), [member/2, append/3, append/2, last/2, numlist/3, clumped/2]).
:- autoload(library(apply), [maplist/2, maplist/3, include/3, exclude/3, foldl/4, foldl/5]).
:- autoload(library(option), [option/2, option/3]).
:- autoload(library(aggregate), [aggregate_all/3]).
:- autoload(library(process), [process_create/3, process_wait/2]).
:- autoload(library(readutil), [read_stream_to_codes/2, read_file_to_string/3]).
:- autoload(library(filesex), [directory_file_path/3, make_directory_path/1]).
:- use_module(library(plocrl/experiment),
              [ experiment_prepare/3, experiment_prepared/3, experiment_out_dir/2,
                run_job/3 ]).
:- use_module(library(plocrl/results), [result_done/3, write_file_atomically/2]).
:- use_module(library(plocrl/cache), [plocrl_cache_dir/1]).

/** <module> An experiment's jobs as a Slurm job array

An experiment is a grid of independent jobs (trial × class, one per
trial for the tree learner), each saved atomically as its own result
file (library(plocrl/results)). This module spreads them over a Slurm
cluster without a scheduler of its own:

  - slurm_submit/2 prepares every experiment of the run once (scenes
    listed and segmented into the disk cache, examples, the split in the
    out folder), cuts the run's jobs into slices, writes the plan to
    Dir/slurm/plan.pl (and plan_N.pl for its N slices) and submits one `sbatch` job array over the slices
    that still lack a result, plus a job that depends on it
    (`--dependency=afterany`) and writes the tables and the report. It
    prints the job ids and returns.
  - Each array task runs the same verb with `--jobs-slice I/N`
    (slurm_run_slice/2): it prepares the experiments its slice touches
    (the segmentations come from the shared disk cache) and runs the
    slice's jobs that have no result yet, one after the other.
  - slurm_status/2 counts the plan's jobs done (a result file), running
    and pending (their task's state in squeue/sacct) and failed (no
    result and their task no longer queued).

A run is `slurm_run(Verb, Experiments, Dir, TaskArgv, TablesCommands,
RunOptions)`: Verb the front end's verb (learn, ablation), TaskArgv its
arguments without the Slurm options, TablesCommands the front-end
command lines (lists of arguments) the dependent job runs, RunOptions
those of experiment_prepare/3.

Invariants. The slices depend only on the experiments and the slice
count: the plan of a resubmission is the same as the first, and a task
finds its jobs by its index alone. A job is done exactly when its result
file is there, so a killed task loses only the job it was running, and
the next submission submits exactly the slices with a job missing. The
tables are written by the same code from the same results as in a local
run, so they are the same bytes (tests/prolog/test_slurm.pl compares
them with cmp).
*/

%!  slurm_option(?Name, ?Key, ?Type) is nondet.
%!  slurm_option_meta(?Key, ?Meta) is nondet.
%!  slurm_option_help(?Key, ?Help) is nondet.
%
%   The options of a verb that submits to Slurm (learn, ablation), in the
%   form of library(plocrl/cli)'s declarations: slurm_argv/4 reads them
%   before the verb's own, and these declare them for the usage. The help
%   of --slurm, --jobs-per-task and --jobs-slice is the verb's own.

slurm_option(slurm, slurm, boolean).
slurm_option(partition, partition, atom).
slurm_option(max_parallel, max_parallel, integer).
slurm_option(sbatch_arg, sbatch_arg, atom).
slurm_option(jobs_per_task, jobs_per_task, integer).
slurm_option(jobs_slice, jobs_slice, atom).

slurm_option_meta(partition, 'P').
slurm_option_meta(max_parallel, 'K').
slurm_option_meta(sbatch_arg, 'ARG').
slurm_option_meta(jobs_per_task, 'M').
slurm_option_meta(jobs_slice, 'I/N').

slurm_option_help(partition, "with --slurm: the Slurm partition").
slurm_option_help(max_parallel, "with --slurm: at most K tasks of the array at a time").
slurm_option_help(sbatch_arg, "with --slurm: one more sbatch argument, taken verbatim (--sbatch-arg --time=2:00:00); repeatable").

                 /*******************************
                 *        COMMAND LINE          *
                 *******************************/

%!  slurm_argv(+Argv, -Rest, -TaskArgv, -SlurmOptions) is det.
%
%   Takes the Slurm options out of a verb's Argv before the verb parses
%   the rest: `--slurm`, `--partition P`, `--max-parallel K`,
%   `--sbatch-arg ARG` (ARG taken verbatim, so it may start with a dash;
%   repeatable), `--jobs-per-task M` and `--jobs-slice I/N` (what a task
%   runs). Each takes `--name=value` too. TaskArgv is Rest without
%   `--fresh` and `--max-jobs N`, which a task must not repeat.
%   SlurmOptions: slurm(true), partition(P), max_parallel(K),
%   sbatch_arg(A)..., jobs_per_task(M), jobs_slice(I, N).
%
%   @error domain_error(slurm_option, Text) on a bad value or a Slurm
%   option without `--slurm`.
slurm_argv(Argv, Rest, TaskArgv, SOs) :-
    take_slurm(Argv, Rest, SOs),
    check_slurm_options(SOs),
    drop_local_only(Rest, TaskArgv).

take_slurm([], [], []).
take_slurm([A|As], Rest, SOs) :-
    (   A == '--slurm'
    ->  SOs = [slurm(true)|SOs1], take_slurm(As, Rest, SOs1)
    ;   slurm_valued(A, Name, As, Value, As1)
    ->  slurm_value(Name, Value, O),
        SOs = [O|SOs1], take_slurm(As1, Rest, SOs1)
    ;   Rest = [A|Rest1], take_slurm(As, Rest1, SOs)
    ).

slurm_valued(A, Name, As, Value, As1) :-
    atom(A),
    member(Name, [partition, max_parallel, sbatch_arg, jobs_per_task, jobs_slice]),
    dashed(Name, Flag),
    (   A == Flag
    ->  (   As = [Value|As1] -> true
        ;   format(atom(M), '~w needs a value', [Flag]), domain_error(slurm_option, M)
        )
    ;   atom_concat(Flag, '=', Prefix), atom_concat(Prefix, Value, A)
    ->  As1 = As
    ), !.

dashed(Name, Flag) :-
    atomic_list_concat(Parts, '_', Name),
    atomic_list_concat(Parts, '-', D),
    atom_concat('--', D, Flag).

slurm_value(partition, V, partition(V)).
slurm_value(sbatch_arg, V, sbatch_arg(V)).
slurm_value(max_parallel, V, max_parallel(K)) :- positive_value('--max-parallel', V, K).
slurm_value(jobs_per_task, V, jobs_per_task(K)) :- positive_value('--jobs-per-task', V, K).
slurm_value(jobs_slice, V, jobs_slice(I, N)) :-
    (   atomic_list_concat([IA, NA], '/', V),
        catch(( atom_number(IA, I), atom_number(NA, N) ), _, fail),
        integer(I), integer(N), N > 0, I >= 0, I < N
    ->  true
    ;   format(atom(M), '--jobs-slice wants I/N with 0 =< I < N, not ~w', [V]),
        domain_error(slurm_option, M)
    ).

positive_value(Flag, V, K) :-
    (   catch(atom_number(V, K), _, fail), integer(K), K > 0
    ->  true
    ;   format(atom(M), '~w wants a positive integer, not ~w', [Flag, V]),
        domain_error(slurm_option, M)
    ).

check_slurm_options(SOs) :-
    (   memberchk(jobs_slice(_, _), SOs), memberchk(slurm(true), SOs)
    ->  domain_error(slurm_option, '--jobs-slice is what a task of --slurm runs: give one of them')
    ;   \+ memberchk(slurm(true), SOs),
        member(O, SOs), O \= jobs_slice(_, _)
    ->  functor(O, N, _), dashed(N, F),
        format(atom(M), '~w goes with --slurm', [F]),
        domain_error(slurm_option, M)
    ;   true
    ).

drop_local_only([], []).
drop_local_only([A|As], Out) :-
    (   memberchk(A, ['--fresh', '--no-fresh', '--fresh=true', '--fresh=false'])
    ->  drop_local_only(As, Out)
    ;   A == '--max-jobs', As = [_|As1]
    ->  drop_local_only(As1, Out)
    ;   atom(A), sub_atom(A, 0, _, _, '--max-jobs=')
    ->  drop_local_only(As, Out)
    ;   Out = [A|Out1], drop_local_only(As, Out1)
    ).

:- multifile prolog:error_message//1.
prolog:error_message(domain_error(Kind, Text)) -->
    { memberchk(Kind, [slurm_option, slurm_plan, slurm_run, jobs]) },
    [ '~w'-[Text] ].
prolog:error_message(slurm(Command, Status, Text)) -->
    [ '~w failed (status ~w): ~s'-[Command, Status, Text] ].

                 /*******************************
                 *             JOBS             *
                 *******************************/

%!  slurm_run_jobs(+Run, -Jobs) is det.
%
%   Prepares every experiment of Run (without the feature
%   precomputation: that is the tasks' part) and lists all its jobs, done
%   or not: job(Out, Trial, Key, Classes), Key the class (or
%   multiclass_tree for a tree job), Classes the classes whose results
%   make the job done. Per experiment class by class, then trial by
%   trial, so that a slice's jobs share a class (the engine's group
%   cache) as a local run's threads do.
slurm_run_jobs(slurm_run(_, Exps, _, _, _, RunOs), Jobs) :-
    findall(Js,
            ( member(Exp, Exps),
              experiment_prepare(Exp, [precompute(false)|RunOs], Prep),
              prep_jobs(Prep, Js) ),
            Jss),
    append(Jss, Jobs).

prep_jobs(Prep, Jobs) :-
    experiment_prepared(Prep, out, Out),
    experiment_prepared(Prep, trials, Trials),
    experiment_prepared(Prep, classes, Classes),
    (   experiment_prepared(Prep, learner, tree)
    ->  findall(job(Out, T, multiclass_tree, Classes), member(trial(T, _), Trials), Jobs)
    ;   findall(job(Out, T, C, [C]), ( member(C, Classes), member(trial(T, _), Trials) ), Jobs)
    ).

job_done(job(Out, T, _, Classes)) :-
    forall(member(C, Classes), result_done(Out, T, C)).

%!  slurm_slices(+Jobs, +Count, -Slices) is det.
%
%   Jobs cut into Count contiguous slices of sizes differing by one at
%   most: slice(I, Jobs) for I in 0..Count-1.
slurm_slices(Jobs, N, Slices) :-
    must_be(positive_integer, N),
    length(Jobs, All),
    N1 is N - 1,
    numlist(0, N1, Is),
    foldl(take_slice(All, N), Is, Slices, Jobs, []).

take_slice(All, N, I, slice(I, Js), Rest0, Rest) :-
    Size is ((I + 1) * All) // N - (I * All) // N,
    length(Js, Size),
    append(Js, Rest, Rest0).

                 /*******************************
                 *            SUBMIT            *
                 *******************************/

%!  slurm_submit(+Run, +SlurmOptions) is det.
%
%   Prepares Run, writes its plan and submits the job array over the
%   slices with a job not done, then the dependent tables job; prints
%   what it submitted. With every job done it submits the tables job
%   alone. SlurmOptions: partition(P), max_parallel(K), sbatch_arg(A)
%   (each passed to both sbatch calls), jobs_per_task(M) (default 1).
%
%   @error slurm(sbatch, Status, Text) when sbatch fails.
slurm_submit(Run, SOs) :-
    Run = slurm_run(Verb, _, Dir, TaskArgv, Tables, _),
    slurm_run_jobs(Run, Jobs),
    length(Jobs, All),
    (   All =:= 0 -> domain_error(jobs, 'the run has no jobs') ; true ),
    option(jobs_per_task(M), SOs, 1),
    N is (All + M - 1) // M,
    slurm_slices(Jobs, N, Slices),
    slurm_dir(Dir, SD),
    % plan.pl is the last plan (status reads it), plan_N.pl the plan of N
    % slices (tasks read it): a task of an earlier submission with another
    % --jobs-per-task still finds its slice
    directory_file_path(SD, 'plan.pl', PlanFile),
    task_plan_file(SD, N, TaskPlan),
    forall(member(F, [TaskPlan, PlanFile]),
           write_file_atomically(F, write_plan(Verb, TaskArgv, N, Slices))),
    findall(I, ( member(slice(I, Js), Slices), \+ maplist(job_done, Js) ), Todo0),
    % a slice whose task of an earlier submission is still queued is
    % left to it (running it twice would only do the work twice)
    queued_slices(SD, N, Queued, OldArrays),
    exclude(in_list(Queued), Todo0, Todo),
    (   Queued == [] -> true
    ;   length(Queued, NQ),
        format("~w tasks of the last submission are still running or pending: not submitted again~n", [NQ])
    ),
    include(job_done, Jobs, Done), length(Done, ND),
    NToDo is All - ND, length(Todo, NTasks),
    plocrl_cache_dir(Cache),
    findall(O, member(job(O, _, _, _), Jobs), Os0), sort(Os0, Os),
    atomic_list_concat(Os, ', ', OutList),
    (   Cache == ''
    ->  CacheText = 'segment every frame again (the disk cache is off)'
    ;   format(atom(CacheText), 'read the segmentations from the disk cache ~w', [Cache])
    ),
    format("~w of ~w jobs to do, in ~w of ~w tasks; the tasks ~w and write their results to ~w (both must be on a filesystem every node shares)~n",
           [NToDo, All, NTasks, N, CacheText, OutList]),
    sbatch_common(SOs, Verb, Common),
    (   Todo == []
    ->  ArrayId = none,
        After = OldArrays
    ;   array_spec(Todo, SOs, ArraySpec),
        task_script(Verb, TaskArgv, N, TaskScript),
        directory_file_path(SD, 'task_%A_%a.out', TaskLog),
        append(Common, ['--array', ArraySpec, '--output', TaskLog, '--wrap', TaskScript], AArgs),
        sbatch(AArgs, ArrayId),
        format("submitted job array ~w (tasks ~w)~n", [ArrayId, ArraySpec]),
        After = [ArrayId|OldArrays]
    ),
    (   After == []
    ->  Deps = []
    ;   atomic_list_concat([afterany|After], ':', Dep),
        Deps = ['--dependency', Dep]
    ),
    tables_script(Tables, TablesScript),
    directory_file_path(SD, 'tables_%j.out', TablesLog),
    append([Common, Deps, ['--output', TablesLog, '--wrap', TablesScript]], TArgs),
    sbatch(TArgs, TablesId),
    (   After == [] -> AfterText = 'now' ; atomic_list_concat(After, ', ', AT),
                                           format(atom(AfterText), 'after ~w', [AT]) ),
    format("submitted tables job ~w (~w: the tables and the report in ~w)~n",
           [TablesId, AfterText, Dir]),
    get_time(Now),
    record_submission(SD, submission(Now, ArrayId, TablesId, Todo, N)),
    format("./plocrl status ~w shows how far it is~n", [Dir]).

%   The slice indices whose tasks of an earlier submission (of the same
%   slice count) are running or pending, and those submissions' arrays.
queued_slices(SD, N, Queued, Arrays) :-
    submissions(SD, Subs),
    include(same_count(N), Subs, Same),
    slice_states(Same, States),
    findall(I, ( member(I-(_-S), States), slurm_state_kind(S, K), K \== ended ), Queued),
    findall(A, ( member(I, Queued), memberchk(I-(A-_), States) ), As0),
    sort(As0, Arrays).

same_count(N, submission(_, _, _, _, N)).

submissions(SD, Subs) :-
    directory_file_path(SD, 'submissions.pl', F),
    (   exists_file(F) -> read_file_to_terms(F, Subs, []) ; Subs = [] ).

%   Index-(Array-State) of every slice a submission's array holds, the
%   latest submission of a slice winning.
slice_states(Subs, States) :-
    foldl(add_submission_states, Subs, [], States).

add_submission_states(submission(_, ArrayId, _, Todo, _), S0, S) :-
    job_states(ArrayId, Es),
    exclude(in_todo(Todo), S0, S1),
    findall(I-(ArrayId-St), ( member(I, Todo), ( memberchk(I-St, Es) -> true ; St = gone ) ), New),
    append(S1, New, S).

in_todo(Todo, I-_) :- memberchk(I, Todo).

in_list(Xs, X) :- memberchk(X, Xs).

slurm_dir(Dir, SD) :-
    directory_file_path(Dir, slurm, SD),
    make_directory_path(SD).

task_plan_file(SD, N, F) :-
    format(atom(Name), 'plan_~w.pl', [N]),
    directory_file_path(SD, Name, F).

write_plan(Verb, TaskArgv, N, Slices, S) :-
    format(S, '% the Slurm plan: the run\'s jobs cut into ~w slices (library(plocrl/slurm))~n', [N]),
    format(S, '~q.~n', [plan(Verb, TaskArgv, N)]),
    forall(member(Sl, Slices), format(S, '~q.~n', [Sl])).

%   Every submission, newest last: status reads the last one.
record_submission(SD, Sub) :-
    directory_file_path(SD, 'submissions.pl', F),
    (   exists_file(F) -> read_file_to_terms(F, Old, []) ; Old = [] ),
    append(Old, [Sub], New),
    write_file_atomically(F, write_terms(New)).

write_terms(Ts, S) :- forall(member(T, Ts), format(S, '~q.~n', [T])).

sbatch_common(SOs, Verb, Common) :-
    working_directory(Cwd, Cwd),
    format(atom(Name), 'plocrl-~w', [Verb]),
    findall(A, ( option(partition(P), SOs), member(A, ['--partition', P]) ), PA),
    findall(A, member(sbatch_arg(A), SOs), Extra),
    append([['--parsable', '--job-name', Name, '--chdir', Cwd], PA, Extra], Common).

%   "0,2,5-7%K": the slices to run, at most K at a time.
array_spec(Is, SOs, Spec) :-
    ranges(Is, Rs),
    atomic_list_concat(Rs, ',', Spec0),
    (   option(max_parallel(K), SOs) -> format(atom(Spec), '~w%~w', [Spec0, K]) ; Spec = Spec0 ).

ranges([], []).
ranges([I|Is], [R|Rs]) :-
    run_end(Is, I, E, Rest),
    (   E =:= I -> R = I ; format(atom(R), '~w-~w', [I, E]) ),
    ranges(Rest, Rs).

run_end([J|Js], I, E, Rest) :- J =:= I + 1, !, run_end(Js, J, E, Rest).
run_end(Js, I, I, Js).

%   A task runs the verb through the front end of this checkout, on the
%   build the submission used (no build on the nodes).
task_script(Verb, Argv, N, Script) :-
    env_line(Env),
    front_end(Exe),
    maplist(shell_quote, [Exe, Verb|Argv], Qs),
    atomic_list_concat(Qs, ' ', Cmd),
    format(atom(Script), '~w~nexec ~w --jobs-slice "$SLURM_ARRAY_TASK_ID/~w"', [Env, Cmd, N]).

%   The tables job runs each command, then exits with the first failure.
tables_script(Commands, Script) :-
    env_line(Env),
    front_end(Exe),
    findall(Line,
            ( member(Argv, Commands),
              maplist(shell_quote, [Exe|Argv], Qs),
              atomic_list_concat(Qs, ' ', Cmd),
              format(atom(Line), '~w || s=${s:-$?}', [Cmd]) ),
            Lines),
    atomic_list_concat(Lines, '\n', Body),
    format(atom(Script), '~w~ns=~n~w~nexit ${s:-0}', [Env, Body]).

%   The tasks' environment is said in the script, not left to sbatch's
%   --export (a site may default to NONE): the build, the disk cache the
%   submission warmed and the shared data folder of this process.
env_line(Line) :-
    build_dir(Build),
    findall(N=V, ( member(N, ['PLOCRL_SHARED']), getenv(N, V) ), Env0),
    plocrl_cache_dir(Cache),
    (   Cache == '' -> Env1 = Env0 ; Env1 = ['PLOCRL_CACHE'=Cache|Env0] ),
    findall(A, ( member(N=V, ['PLOCRL_NO_BUILD'='1', 'PLOCRL_BUILD_DIR'=Build|Env1]),
                 shell_quote(V, QV), format(atom(A), '~w=~w', [N, QV]) ),
            As),
    atomic_list_concat(['export'|As], ' ', Line).

front_end(Exe) :-
    module_property(plocrl_slurm, file(Here)),
    file_directory_name(Here, D1), file_directory_name(D1, D2), file_directory_name(D2, Root),
    directory_file_path(Root, plocrl, Exe).

%   The build folder of the loaded foreign library (BUILD/lib/plocrl4pl.so).
build_dir(Build) :-
    absolute_file_name(foreign(plocrl4pl), Lib, [file_type(executable), access(read)]),
    file_directory_name(Lib, LibDir),
    file_directory_name(LibDir, Build).

shell_quote(A, Q) :-
    atomic_list_concat(Parts, '\'', A),
    atomic_list_concat(Parts, '\'\\\'\'', Inner),
    format(atom(Q), '\'~w\'', [Inner]).

sbatch(Args, Id) :-
    run_command(sbatch, Args, Status, Out, Err),
    (   Status =:= 0,
        split_string(Out, ";\n", " \n", [IdS|_]), IdS \== "",
        number_string(Id, IdS)
    ->  true
    ;   throw(error(slurm(sbatch, Status, Err), _))
    ).

%   A command's exit status, standard output and error; a command that
%   is not there gives status 127.
run_command(Cmd, Args, Status, Out, Err) :-
    (   absolute_file_name(path(Cmd), _, [access(execute), file_errors(fail)])
    ->  tmp_file(plocrl_slurm_err, EF),
        setup_call_cleanup(
            open(EF, write, ES),
            ( process_create(path(Cmd), Args,
                             [stdin(null), stdout(pipe(O)), stderr(stream(ES)), process(Pid)]),
              read_stream_to_codes(O, OC), close(O),
              process_wait(Pid, exit(Status)) ),
            close(ES)),
        read_file_to_string(EF, Err, []),
        delete_file(EF),
        string_codes(Out, OC)
    ;   Status = 127, Out = "", format(string(Err), "~w is not installed", [Cmd])
    ).

                 /*******************************
                 *          ONE TASK            *
                 *******************************/

%!  slurm_run_slice(+Run, +Slice) is det.
%
%   Slice is jobs_slice(I, N) of a plan of N slices: runs the jobs of
%   slice I that have no result, each experiment prepared once (with the
%   features precomputed, as a local run does). A job that fails is said
%   and the others go on; the task then halts with status 1 (the job is
%   not saved, the next submission runs it again).
%
%   @error domain_error(slurm_plan, ...) when Dir/slurm/plan_N.pl is
%   missing or lacks the slice.
slurm_run_slice(Run, jobs_slice(I, N)) :-
    Run = slurm_run(_, Exps, Dir, _, _, RunOs0),
    slurm_dir(Dir, SD),
    task_plan_file(SD, N, PlanFile),
    (   exists_file(PlanFile),
        read_file_to_terms(PlanFile, Terms, []),
        memberchk(plan(_, _, N), Terms),
        memberchk(slice(I, Jobs), Terms)
    ->  true
    ;   format(atom(M), 'no slice ~w of ~w in ~w: submit with --slurm', [I, N, PlanFile]),
        domain_error(slurm_plan, M)
    ),
    task_threads(RunOs0, RunOs),
    exclude(job_done, Jobs, Todo),
    length(Jobs, NJ), length(Todo, NT),
    format("slice ~w of ~w: ~w jobs, ~w without a result~n", [I, N, NJ, NT]),
    findall(Out, member(job(Out, _, _, _), Todo), Outs0),
    sort(Outs0, Outs),
    foldl(run_experiment_jobs(Exps, Todo, RunOs), Outs, 0, Failed),
    (   Failed =:= 0 -> true
    ;   format(user_error, "slice ~w: ~w jobs failed (not saved; the next submission runs them)~n",
               [I, Failed]),
        halt(1)
    ).

%   A task uses the CPUs Slurm gave it unless --threads says otherwise.
task_threads(RunOs, RunOs) :- option(threads(_), RunOs), !.
task_threads(RunOs, [threads(T)|RunOs]) :-
    (   getenv('SLURM_CPUS_PER_TASK', V), atom_number(V, T0), integer(T0), T0 > 0
    ->  T = T0
    ;   T = 1
    ).

run_experiment_jobs(Exps, Todo, RunOs, Out, F0, F) :-
    (   member(Exp, Exps), experiment_out_dir(Exp, Out)
    ->  true
    ;   existence_error(experiment_with_out, Out)
    ),
    experiment_prepare(Exp, RunOs, Prep),
    findall(T-K, member(job(Out, T, K, _), Todo), Ks),
    foldl(run_one(Prep), Ks, F0, F).

run_one(Prep, T-K, F0, F) :-
    get_time(W0),
    catch(( run_job(Prep, job(T, K), _), Ok = true ), E, Ok = E),
    get_time(W1), W is W1 - W0,
    (   Ok == true
    ->  format("trial ~w ~w: saved in ~2f s~n", [T, K, W]), F = F0
    ;   print_message(error, Ok),
        format(user_error, "trial ~w ~w FAILED~n", [T, K]),
        F is F0 + 1
    ),
    flush_output.

                 /*******************************
                 *            STATUS            *
                 *******************************/

%!  slurm_status(+Dir, -Status) is det.
%
%   The state of the run planned in Dir/slurm: Status is
%   status(Dir, Counts, Tasks, Tables, Submission), Counts the pairs
%   done-N, running-N, pending-N, failed-N (jobs), Tasks the pairs
%   SliceIndex-SlurmState of the slices' tasks (a slice's task is that of
%   the latest submission that held it; gone: no longer known to Slurm),
%   Tables the last tables job's Id-State. A job with its result is done;
%   one without is running or pending as its task is, and failed when its
%   task is no longer queued (ended, failed, cancelled, timed out). States come
%   from sacct, else (no accounting) from squeue, which knows a finished
%   task only for a few minutes: a task it no longer lists ended.
%
%   @error existence_error(slurm_plan, File) when Dir has no plan.
slurm_status(Dir0, status(Dir, Counts, Tasks, Tables, Sub)) :-
    absolute_file_name(Dir0, Dir),
    directory_file_path(Dir, 'slurm/plan.pl', PlanFile),
    (   exists_file(PlanFile) -> true ; existence_error(slurm_plan, PlanFile) ),
    read_file_to_terms(PlanFile, Terms, []),
    memberchk(plan(_, _, N), Terms),
    findall(I-Js, member(slice(I, Js), Terms), Slices),
    directory_file_path(Dir, slurm, SD),
    submissions(SD, Subs),
    (   last(Subs, Sub0) -> Sub = Sub0 ; Sub = none ),
    include(same_count(N), Subs, Same),
    slice_states(Same, SliceStates),
    findall(I-St, member(I-(_-St), SliceStates), Tasks),
    (   Sub = submission(_, _, TablesId, _, _)
    ->  job_states(TablesId, TS),
        (   TS = [_-T|_] -> Tables = TablesId-T ; Tables = TablesId-gone )
    ;   Tables = none
    ),
    findall(State,
            ( member(I-Js, Slices), member(J, Js),
              job_state(J, I, Tasks, Sub, State) ),
            States),
    findall(K-C, ( member(K, [done, running, pending, failed]),
                   aggregate_all(count, member(K, States), C) ),
            Counts).

job_state(J, _, _, _, done) :- job_done(J), !.
job_state(_, I, Tasks, _, State) :-
    memberchk(I-S, Tasks),
    slurm_state_kind(S, State0), State0 \== ended, !,
    State = State0.
job_state(_, _, _, _, failed).

%   Slurm's job states as this module counts them.
slurm_state_kind(S, running) :-
    memberchk(S, ['RUNNING', 'CONFIGURING', 'COMPLETING', 'SUSPENDED', 'STAGE_OUT',
                  'SIGNALING', 'RESIZING']), !.
slurm_state_kind(S, pending) :-
    memberchk(S, ['PENDING', 'REQUEUED', 'REQUEUE_HOLD', 'REQUEUE_FED', 'RESV_DEL_HOLD']), !.
slurm_state_kind(_, ended).

%   Index-State of every element of job Id (the array's tasks; a plain
%   job has the index 0): sacct when accounting answers, else squeue
%   with every state (finished jobs stay there for MinJobAge).
job_states(none, []) :- !.
job_states(Id, States) :-
    format(atom(IdA), '~w', [Id]),
    (   run_command(sacct, ['-n', '-X', '-P', '-j', IdA, '-o', 'JobID,State'], 0, Out, _),
        Out \== ""
    ->  true
    ;   run_command(squeue, ['-h', '-r', '-t', all, '-j', IdA, '-o', '%i|%T'], 0, Out, _)
    ->  true
    ;   Out = ""
    ),
    split_string(Out, "\n", " \r", Lines),
    findall(Ix-S, ( member(L, Lines), element_state(L, IdA, Ix, S) ), States0),
    sort(1, @<, States0, States).

%   "123_4|RUNNING" (or "123|COMPLETED"); sacct writes "CANCELLED by 0";
%   a pending range "123_[5-9%1]" stands for each of its tasks.
element_state(Line, IdA, Ix, State) :-
    split_string(Line, "|", " ", [JobS, StateS|_]),
    split_string(StateS, " ", "", [S0|_]), S0 \== "",
    atom_string(State, S0),
    (   atom_concat(IdA, '_', P), atom_string(JobA, JobS), atom_concat(P, Rest, JobA)
    ->  task_indices(Rest, Ix)
    ;   atom_string(IdA, JobS), Ix = 0
    ).

task_indices(Rest, Ix) :-
    (   atom_number(Rest, Ix) -> true
    ;   atom_concat('[', R1, Rest),
        split_string(R1, "%]", "", [Ranges|_]),
        split_string(Ranges, ",", "", Rs),
        member(R, Rs),
        (   split_string(R, "-", "", [A, B])
        ->  number_string(From, A), number_string(To, B), between(From, To, Ix)
        ;   number_string(Ix, R)
        )
    ).

%!  print_slurm_status(+Stream, +Status) is det.
%
%   Status of slurm_status/2 in lines: the job counts, the tasks' Slurm
%   states, the tables job and the tables in the out folder.
print_slurm_status(S, status(Dir, Counts, Tasks, Tables, Sub)) :-
    sum_list_pairs(Counts, All),
    format(S, "out folder: ~w~n", [Dir]),
    (   Sub = submission(Time, ArrayId, _, Todo, N)
    ->  format_time(atom(When), '%FT%T%z', Time),
        length(Todo, NTodo),
        format(S, "last submission: ~w, array ~w, ~w of ~w tasks~n", [When, ArrayId, NTodo, N])
    ;   format(S, "not submitted~n", [])
    ),
    format(S, "jobs: ~w~n", [All]),
    forall(member(K-C, Counts), format(S, "  ~w: ~w~n", [K, C])),
    findall(St, ( member(_-St, Tasks), St \== gone ), Sts0), msort(Sts0, Sts),
    clumped(Sts, Clumps),
    (   Clumps == [] -> true
    ;   format(S, "tasks by Slurm state:", []),
        forall(member(St-C, Clumps), format(S, " ~w ~w", [St, C])),
        nl(S)
    ),
    (   Tables = Id-State
    ->  format(S, "tables job ~w: ~w~n", [Id, State])
    ;   true
    ),
    (   member(T, ['table_7_2.md', 'ablation.md']),
        directory_file_path(Dir, T, TF), exists_file(TF)
    ->  format(S, "tables: ~w~n", [TF])
    ;   format(S, "tables: not written yet~n", [])
    ),
    (   memberchk(failed-F, Counts), F > 0
    ->  format(S, "the same command with --slurm resubmits the ~w jobs without a result~n", [F])
    ;   true
    ).

sum_list_pairs(Ps, Sum) :- aggregate_all(sum(C), member(_-C, Ps), Sum).

