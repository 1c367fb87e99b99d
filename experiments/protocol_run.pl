% ./plocrl protocol [--only NAME] [--threads N] [--tables-only]: the
% leave-classes-out protocol (experiments/protocol.pl,
% experiments/lib/protocol.pl). Every run is resumable; the tables go to
% out/protocol/protocol.md.
:- use_module(library(main)).
:- use_module(library(option)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/experiments_path)).
:- use_module(plocrl_experiments(protocol)).
:- use_module(library(plocrl/dataset), [resolve_path/3]).
:- use_module(library(plocrl/cli), [cli_options/3]).

:- initialization(main, main).

opt_type(only, only, atom).
opt_type(threads, threads, integer).
opt_type(quiet, quiet, boolean).
opt_type(definitions, definitions, atom).
opt_type(table_dir, table_dir, atom).

opt_meta(only, 'NAME').
opt_meta(definitions, 'FILE').
opt_meta(table_dir, 'DIR').

opt_help(help(usage), " [--only NAME] [--threads N] [--table-dir DIR]").
opt_help(only, "run one protocol of the definitions only (uw)").
opt_help(threads, "worker threads per experiment (default: the cores)").
opt_help(quiet, "no progress bar").
opt_help(definitions, "the protocol's definitions (default experiments/protocol.pl)").
opt_help(table_dir, "where the tables go (default out/protocol)").

main(Argv) :-
    cli_options(protocol, Argv, Opts),
    option(definitions(D0), Opts, project('experiments/protocol.pl')),
    resolve_path(D0, '.', D),
    findall(O, ( member(K, [only, threads, quiet, table_dir]),
                 O =.. [K, _], option(O, Opts) ), ROs),
    catch(protocol_run(D, ROs), E, ( print_message(error, E), halt(2) )).
