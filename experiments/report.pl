% ./plocrl report DIR [--out FILE] [--no-pictures] [--time-limit SECONDS]
%
% Writes the HTML report of the experiment folder DIR (library(plocrl/report)):
% DIR/report.html, its pictures in DIR/report_files/. Prints the page's path
% and what it holds.

:- use_module(library(plocrl/cli), [cli_help_exit/2, cli_usage_halt/3]).
:- use_module(library(plocrl/report)).
:- use_module(library(lists), [member/2]).
:- use_module(library(apply), [exclude/3, maplist/3]).

:- initialization(main, main).

main :-
    current_prolog_flag(argv, Argv),
    cli_help_exit(Argv, usage_text),
    parse(Argv, [], Opts0, Dirs),
    (   Dirs = [Dir0] -> true ; usage("give one experiment folder DIR") ),
    % the user's paths are the current folder's
    absolute_file_name(Dir0, Dir),
    (   exists_directory(Dir) -> true
    ;   format(string(M), "~w is not a folder", [Dir]), usage(M)
    ),
    maplist(absolute_out, Opts0, Opts),
    catch(run(Dir, Opts), E, failed(E)).

absolute_out(out(F), out(A)) :- !, absolute_file_name(F, A).
absolute_out(O, O).

failed(error(existence_error(experiment_folder, Dir), _)) :- !,
    format(user_error, "plocrl report: no results (trial_*/*.result) in ~w~n", [Dir]),
    halt(1).
failed(E) :-
    print_message(error, E),
    halt(1).

run(Dir, Opts) :-
    get_time(T0),
    experiment_outcomes(Dir, Opts, Outcomes),
    write_report(Dir, [outcomes(Outcomes)|Opts]),
    get_time(T1),
    (   memberchk(out(Page), Opts) -> true ; directory_file_path(Dir, 'report.html', Page) ),
    Outcomes = outcomes(Results, Trials),
    length(Results, NR),
    length(Trials, NT),
    aggregate_all(sum(FP), ( member(trial(_, _, B), Trials), member(binary(_, _, FP, _, _, _, _), B) ), NFP),
    aggregate_all(sum(FN), ( member(trial(_, _, B), Trials), member(binary(_, _, _, FN, _, _, _), B) ), NFN),
    confusion_matrix(Outcomes, Classes, _),
    length(Classes, NC),
    Secs is T1 - T0,
    format("~w: ~d results (~d trials, ~d classes), ~d false positives, ~d false negatives, in ~1f s~n",
           [Page, NR, NT, NC, NFP, NFN, Secs]).

usage(Msg) :-
    cli_usage_halt(report, usage_text, Msg).

usage_text(S) :-
    format(S, "usage: ./plocrl report DIR [--out FILE] [--no-pictures] [--time-limit SECONDS]~n", []),
    format(S, "~nWrites the HTML report of the experiment folder DIR (a relative DIR is the~n", []),
    format(S, "current folder's): DIR/report.html (or FILE), its pictures in DIR/report_files/.~n", []),
    format(S, "  --help, -h  this text~n", []).

parse([], Opts, Opts, []).
parse(['--out', F|R], O0, O, Ds) :- !, parse(R, [out(F)|O0], O, Ds).
parse(['--no-pictures'|R], O0, O, Ds) :- !, parse(R, [pictures(false)|O0], O, Ds).
parse(['--time-limit', S|R], O0, O, Ds) :- !,
    (   atom_number(S, N), N > 0 -> true ; usage("--time-limit needs a positive number") ),
    parse(R, [time_limit(N)|O0], O, Ds).
parse([A|_], _, _, _) :-
    sub_atom(A, 0, _, _, '--'), !,
    format(string(M), "unknown option ~w (or a missing value)", [A]),
    usage(M).
parse([D|R], O0, O, [D|Ds]) :- parse(R, O0, O, Ds).
