% ./plocrl ablation [--only uw|osd] [--threads N] [--tables-only]: the
% ablation (experiments/ablation.pl, experiments/lib/ablation.pl). Runs every
% variant and baseline not complete yet (each resumable), skips those whose
% spec or library is not there yet, then writes the tables to out/ablation/
% (ablation.md, GROUP.md, GROUP.csv, GROUP_classes.csv). With --slurm the
% variants' jobs without a result go to a Slurm job array
% (library(plocrl/slurm)), the baselines run here first, and a dependent job
% writes the tables.
:- use_module(library(main)).
:- use_module(library(option)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/experiments_path)).
:- use_module(plocrl_experiments(ablation)).
:- use_module(library(plocrl/dataset), [resolve_path/3]).
:- use_module(library(plocrl/cli), [cli_options/3, cli_usage_catch/3]).
:- use_module(library(plocrl/experiment), [experiment_definition/3]).
:- use_module(library(plocrl/slurm), [slurm_argv/4, slurm_submit/2, slurm_run_slice/2,
                                      slurm_option/3, slurm_option_meta/2, slurm_option_help/2]).
:- use_module(library(lists), [append/3, append/2, member/2]).

:- initialization(main, main).

opt_type(only, only, atom).
opt_type(threads, threads, integer).
opt_type(tables_only, tables_only, boolean).
opt_type(quiet, quiet, boolean).
opt_type(definitions, definitions, atom).
opt_type(table_dir, table_dir, atom).
opt_type(max_jobs, max_jobs, number).
opt_type(precompute, precompute, boolean).
% the Slurm options (library(plocrl/slurm)), last in the usage
opt_type(Name, Key, Type) :- slurm_option(Name, Key, Type).

opt_meta(only, 'GROUP').
opt_meta(definitions, 'FILE').
opt_meta(table_dir, 'DIR').
opt_meta(max_jobs, 'N').
opt_meta(Key, Meta) :- slurm_option_meta(Key, Meta).

opt_help(help(usage), " [--only uw|osd] [--threads N] [--tables-only] [--table-dir DIR] [--slurm ...]").
opt_help(only, "run one group only: uw (uw-objects) or osd (boxes against cylinders)").
opt_help(threads, "worker threads per experiment (default: the cores)").
opt_help(tables_only, "run nothing, collect the finished runs into the tables").
opt_help(quiet, "no progress bar").
opt_help(definitions, "the ablation's definitions (default experiments/ablation.pl)").
opt_help(table_dir, "where the tables go (default out/ablation)").
opt_help(max_jobs, "stop after N jobs of each variant (0: only write the tables of what is there)").
opt_help(precompute, "compute all features of a variant's spec before its jobs (the default)").
opt_help(slurm, "run the baselines here, prepare every variant (scenes segmented into the disk cache, split), then submit the variants' jobs without a result as one Slurm job array and a dependent job that writes the tables; prints the job ids and returns (./plocrl status TABLE-DIR follows it; the same command resubmits what is missing). The out folders and $PLOCRL_CACHE must be on a filesystem the nodes share").
opt_help(jobs_per_task, "with --slurm: jobs per array task (default 1)").
opt_help(jobs_slice, "run slice I of the N of the Slurm plan in the table folder (what each array task of --slurm runs)").
opt_help(Key, Help) :- slurm_option_help(Key, Help).

main(Argv0) :-
    cli_usage_catch(ablation, user, slurm_argv(Argv0, Argv, TaskArgv, SlurmOs)),
    cli_options(ablation, Argv, Opts),
    option(definitions(D0), Opts, project('experiments/ablation.pl')),
    resolve_path(D0, '.', D),
    findall(O, ( member(K, [only, threads, tables_only, quiet, table_dir, max_jobs, precompute]),
                 O =.. [K, _], option(O, Opts) ), ROs),
    (   SlurmOs == []
    ->  catch(ablation_run(D, ROs), E, ( print_message(error, E), halt(2) ))
    ;   catch(ablation_slurm(D, ROs, TaskArgv, SlurmOs), E, ( print_message(error, E), halt(2) ))
    ).

%   --slurm: the variants that can run, as one run of library(plocrl/slurm)
%   planned in the table folder; its tables job is this verb again,
%   running no job (each variant's tables, then the ablation's).
ablation_slurm(File, ROs, TaskArgv, SlurmOs) :-
    ablation_selected(File, ROs, Groups),
    findall(Label-Exp, ( member(ablation(_, _, Vs, _), Groups), member(Label-Name, Vs),
                         experiment_definition(File, Name, Exp) ),
            LEs),
    findall(Exp, ( member(_-Exp, LEs), \+ ablation_variant_missing(Exp, _) ), Exps),
    option(table_dir(TD0), ROs, project('out/ablation')),
    resolve_path(TD0, '.', TD),
    include([O]>>( O =.. [K, _], memberchk(K, [threads, quiet, precompute]) ), ROs, RunOs),
    % first, so that they win over the user's (option/2 takes the first)
    Tables = [ablation, '--max-jobs', '0', '--precompute=false'|TaskArgv],
    Run = slurm_run(ablation, Exps, TD, TaskArgv, [Tables], RunOs),
    (   option(jobs_slice(I, N), SlurmOs)
    ->  slurm_run_slice(Run, jobs_slice(I, N))
    ;   forall(( member(Label-Exp, LEs), ablation_variant_missing(Exp, Why) ),
               ( Exp = experiment(Name, _),
                 format("~w (~w): not run, ~w~n", [Label, Name, Why]) )),
        forall(member(ablation(G, _, _, B), Groups),
               ( ablation_baseline(File, B, RunOs, Rs), length(Rs, NB),
                 format("baseline of ~w: ~w results~n", [G, NB]) )),
        slurm_submit(Run, SlurmOs)
    ).
