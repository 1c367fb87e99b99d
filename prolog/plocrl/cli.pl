:- module(plocrl_cli,
          [ cli_options/4,              % +Verb, :Argv, -Positional, -Options
            cli_options/3,              % +Verb, :Argv, -Options
            cli_usage/3,                % +Verb, +Module, +Stream
            cli_usage_error/3,          % +Verb, +Module, +Message
            cli_usage_catch/3,          % +Verb, +Module, :Goal
            cli_help_exit/2,            % +Argv, :UsageText
            cli_usage_halt/3            % +Verb, :UsageText, +Message
          ]).
:- autoload(library(main), [argv_options/4]).
:- autoload(library(lists), [member/2, max_list/2]).
:- autoload(library(apply), [maplist/3, exclude/3]).

:- meta_predicate
    cli_options(+, :, -, -),
    cli_options(+, :, -),
    cli_usage_catch(+, +, 0),
    cli_help_exit(+, 1),
    cli_usage_halt(+, 1, +).

/** <module> The front end's command-line convention

Every verb of `./plocrl` that is a Prolog script reads its options the
same way. The options are declared as library(main) declares them, by
`opt_type(Name, Key, Type)` and `opt_help(Key, Text)` facts in the
script's module (with `opt_help(help(usage), Text)` for the synopsis and
`opt_meta(Key, Meta)` for a value's name); this module adds what
library(main) does differently from the other verbs:

  - `--help` or `-h` anywhere prints the usage to standard output and
    exits 0 (library(main) prints it to standard error, only when it is
    the sole argument);
  - the usage names the front end (`./plocrl learn ...`), not swipl,
    and spells every option with dashes (`--neg-percent`);
  - an unknown option or a bad value is an error that names it, followed
    by the usage on standard error, exit status 2.
*/

%!  cli_options(+Verb, :Argv, -Positional, -Options) is det.
%
%   Parses Argv with the opt_type/3 facts of the calling module. Halts
%   with status 0 after printing the usage when Argv asks for help, and
%   with status 2 after printing the error and the usage when Argv is
%   not valid.
cli_options(Verb, M:Argv, Positional, Options) :-
    cli_help_exit(Argv, cli_usage(Verb, M)),
    catch(argv_options(M:Argv, Positional, Options, []),
          error(opt_error(E), _),
          option_error(Verb, M, E)).

%!  cli_options(+Verb, :Argv, -Options) is det.
%
%   As cli_options/4 for a verb that takes no positional argument: one
%   in Argv is a usage error that names them.
cli_options(Verb, M:Argv, Options) :-
    cli_options(Verb, M:Argv, Positional, Options),
    (   Positional == []
    ->  true
    ;   format(string(Msg), "unexpected arguments ~w", [Positional]),
        cli_usage_error(Verb, M, Msg)
    ).

%!  cli_usage_catch(+Verb, +Module, :Goal) is semidet.
%
%   Calls Goal; an error it raises is a usage error of Verb (its message,
%   then the usage of Module's declarations, exit status 2).
cli_usage_catch(Verb, M, Goal) :-
    catch(Goal, E, ( message_to_codes(E, Codes), cli_usage_error(Verb, M, Codes) )).

option_error(Verb, M, unknown_option(_:Opt)) :- !,
    dashed(Opt, D),
    format(string(Msg), "unknown option --~w", [D]),
    cli_usage_error(Verb, M, Msg).
option_error(Verb, M, E) :-
    message_to_codes(error(opt_error(E), _), Codes),
    cli_usage_error(Verb, M, Codes).

message_to_codes(E, Codes) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

%!  cli_usage_error(+Verb, +Module, +Message) is det.
%
%   Prints `plocrl VERB: Message` and the usage to standard error and
%   halts with status 2.
cli_usage_error(Verb, M, Message) :-
    format(user_error, "plocrl ~w: ~s~n", [Verb, Message]),
    cli_usage(Verb, M, user_error),
    halt(2).

%!  cli_help_exit(+Argv, :UsageText) is det.
%
%   For a verb that writes its own usage text: when Argv holds `--help`
%   or `-h`, wherever it stands, calls UsageText on standard output and
%   halts with status 0; otherwise succeeds.
cli_help_exit(Argv, UsageText) :-
    (   ( memberchk('--help', Argv) ; memberchk('-h', Argv) )
    ->  call(UsageText, user_output),
        halt(0)
    ;   true
    ).

%!  cli_usage_halt(+Verb, :UsageText, +Message) is det.
%
%   As cli_usage_error/3 for a verb that writes its own usage text:
%   prints `plocrl VERB: Message`, calls UsageText on standard error and
%   halts with status 2.
cli_usage_halt(Verb, UsageText, Message) :-
    format(user_error, "plocrl ~w: ~w~n", [Verb, Message]),
    call(UsageText, user_error),
    halt(2).

%!  cli_usage(+Verb, +Module, +Stream) is det.
%
%   Writes the usage of Verb from Module's declarations: the synopsis,
%   the header, one line per option (dashed, with its value's name) and
%   the footer.
cli_usage(Verb, M, S) :-
    (   in(M:opt_help(help(usage), U)) -> true ; U = " [options]" ),
    format(S, "usage: ./plocrl ~w~w~n", [Verb, U]),
    (   in(M:opt_help(help(header), H)) -> format(S, "~n~w~n", [H]) ; true ),
    findall(Flag-Help, option_line(M, Flag, Help), Lines),
    (   Lines == []
    ->  true
    ;   format(S, "~noptions:~n", []),
        maplist([F-_, W]>>atom_length(F, W), Lines, Ws),
        max_list(Ws, W0),
        Width is max(min(W0, 28) + 4, 14),   % 14: room for --help, -h
        forall(member(F-Help, Lines), option_usage_line(S, Width, F, Help))
    ),
    (   var(Width) -> Width = 14 ; true ),
    format(S, "  --help, -h~t~*|this text~n", [Width]),
    (   in(M:opt_help(help(footer), Ft)) -> format(S, "~n~w~n", [Ft]) ; true ).

option_line(M, Flag, Help) :-
    in(M:opt_type(Opt, Key, Type)),
    Key \== help,
    atom_length(Opt, L), L > 1,
    dashed(Opt, D),
    (   Type == boolean
    ->  format(atom(Flag), "--~w", [D])
    ;   (   in(M:opt_meta(Key, Meta)) -> true ; type_meta(Type, Meta) ),
        format(atom(Flag), "--~w ~w", [D, Meta])
    ),
    (   in(M:opt_help(Key, Help)) -> true ; Help = "" ).

%   The help wrapped to 79 columns beside the flag; a long flag gets its
%   help on the next line.
option_usage_line(S, Width, Flag, Help) :-
    atom_length(Flag, L),
    split_string(Help, " ", " ", Words0),
    exclude(==(""), Words0, Words),
    Room is max(20, 79 - Width),
    wrap(Words, Room, Lines),
    (   L + 2 >= Width
    ->  format(S, "  ~w~n", [Flag]), Rest = Lines
    ;   Lines = [First|Rest]
    ->  format(S, "  ~w~t~*|~s~n", [Flag, Width, First])
    ;   format(S, "  ~w~n", [Flag]), Rest = []
    ),
    forall(member(Line, Rest), format(S, "~t~*|~s~n", [Width, Line])).

wrap([], _, []).
wrap([W|Ws], Room, [Line|Lines]) :-
    take_line(Ws, Room, W, Line, Rest),
    wrap(Rest, Room, Lines).

take_line([W|Ws], Room, Line0, Line, Rest) :-
    string_length(Line0, L0), string_length(W, LW),
    L0 + 1 + LW =< Room, !,
    atomic_list_concat([Line0, W], ' ', Line1),
    take_line(Ws, Room, Line1, Line, Rest).
take_line(Ws, _, Line0, Line, Ws) :-
    atom_string(Line0, Line).

type_meta(integer, 'N') :- !.
type_meta(nonneg, 'N') :- !.
type_meta(natural, 'N') :- !.
type_meta(number, 'X') :- !.
type_meta(float, 'X') :- !.
type_meta(oneof(L), Meta) :- !, atomic_list_concat(L, '|', Meta).
type_meta(_, 'VALUE').

dashed(Opt, D) :-
    atomic_list_concat(Parts, '_', Opt),
    atomic_list_concat(Parts, '-', D).

in(M:Goal) :-
    functor(Goal, N, A),
    current_predicate(M:N/A),
    call(M:Goal).

%@ ?- cli_usage(ablation, user, user_output).   % in ablation_run.pl
%@ usage: ./plocrl ablation [--only uw|osd] [--threads N] [--tables-only] [--table-dir DIR]
%@ ...
