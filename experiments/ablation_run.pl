% ./plocrl ablation [--only uw|osd] [--threads N] [--tables-only]: the
% ablation (experiments/ablation.pl, library(plocrl/ablation)). Runs every
% variant and baseline not complete yet (each resumable), skips those whose
% spec or library is not there yet, then writes the tables to out/ablation/
% (ablation.md, GROUP.md, GROUP.csv, GROUP_classes.csv).
:- use_module(library(main)).
:- use_module(library(option)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/ablation)).
:- use_module(library(plocrl/dataset), [resolve_path/3]).
:- use_module(library(plocrl/cli), [cli_options/4, cli_usage_error/3]).

:- initialization(main, main).

opt_type(only, only, atom).
opt_type(threads, threads, integer).
opt_type(tables_only, tables_only, boolean).
opt_type(quiet, quiet, boolean).
opt_type(definitions, definitions, atom).
opt_type(table_dir, table_dir, atom).

opt_meta(only, 'GROUP').
opt_meta(definitions, 'FILE').
opt_meta(table_dir, 'DIR').

opt_help(help(usage), " [--only uw|osd] [--threads N] [--tables-only] [--table-dir DIR]").
opt_help(only, "run one group only: uw (uw-objects) or osd (boxes against cylinders)").
opt_help(threads, "worker threads per experiment (default: the cores)").
opt_help(tables_only, "run nothing, collect the finished runs into the tables").
opt_help(quiet, "no progress bar").
opt_help(definitions, "the ablation's definitions (default experiments/ablation.pl)").
opt_help(table_dir, "where the tables go (default out/ablation)").

main(Argv) :-
    cli_options(ablation, Argv, Positional, Opts),
    (   Positional == [] -> true
    ;   format(string(M), "unexpected arguments ~w", [Positional]),
        cli_usage_error(ablation, user, M)
    ),
    option(definitions(D0), Opts, project('experiments/ablation.pl')),
    resolve_path(D0, '.', D),
    findall(O, ( member(K, [only, threads, tables_only, quiet, table_dir]),
                 O =.. [K, _], option(O, Opts) ), ROs),
    catch(ablation_run(D, ROs), E, ( print_message(error, E), halt(2) )).
