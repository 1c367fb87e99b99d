:- module(test_cli, [test_cli/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(process)).
:- use_module(library(filesex)).
:- use_module(library(readutil)).
:- use_module(front_end, [front_end/5, front_end/6, checkout_root/1]).

/** <module> End-to-end tests of the front end's command-line convention

Each test runs `./plocrl VERB ...` of this checkout as a user does, from
a fresh temporary folder, on the build whose foreign library is loaded
(PLOCRL_BUILD_DIR, with PLOCRL_NO_BUILD so that no test but the quiet
build's builds):

  - `--help` and `-h` on every verb print its usage, naming the front
    end, to standard output, exit 0 and do nothing else;
  - an unknown option is an error naming it, with the usage, exit 2;
  - relative paths (`learn --out`, `report DIR`) are the current folder's;
  - `learn --list` shows the experiments, datasets and specs;
  - a refused resume says why and how to start over;
  - an up-to-date build is quiet.
*/

test_cli :-
    run_tests([cli]).

fresh_dir(D) :- tmp_file(plocrl_cli, D), make_directory(D).
remove_dir(D) :- catch(delete_directory_and_contents(D), _, true).

%   The verbs, each with the arguments that reach its option parser.
verb_args(segment, [segment]).
verb_args(simulate, [simulate]).
verb_args(classify, [classify]).
verb_args(label, [label]).
verb_args('label manual', [label, manual]).
verb_args(report, [report]).
verb_args(bench, [bench]).
verb_args('bench pipeline', [bench, pipeline]).
verb_args(demo, [demo]).
verb_args(learn, [learn]).
verb_args(ablation, [ablation]).
verb_args(protocol, [protocol]).
verb_args(shell, [shell]).
verb_args(build, [build]).
verb_args(test, [test]).
verb_args(cache, [cache]).
verb_args(status, [status]).

%   What the usage's first line names ('label manual' prints label's).
usage_verb('label manual', label) :- !.
usage_verb(V, V).

%   Names and modification times of everything under Dir.
tree_state(Dir, State) :-
    (   exists_directory(Dir)
    ->  findall(F-T, ( directory_member(Dir, F, [recursive(true)]),
                       time_file(F, T) ), State0),
        msort(State0, State)
    ;   State = none
    ).

:- begin_tests(cli).

test(help_on_every_verb, [setup(fresh_dir(D)), cleanup(remove_dir(D)),
                          forall(( verb_args(Verb, Args), member(Flag, ['--help', '-h']) ))]) :-
    checkout_root(Root),
    directory_file_path(Root, 'out/demo', Demo),
    tree_state(Demo, Before),
    append(Args, [Flag], Argv),
    front_end(D, Argv, Status, Output, Errors),
    assertion(Status == 0),
    usage_verb(Verb, UV),
    format(string(First), "usage: ./plocrl ~w", [UV]),
    assertion(sub_string(Output, 0, _, _, First)),
    assertion(Errors == ""),
    % the front end's usage, not library(main)'s swipl command line
    assertion(\+ sub_string(Output, _, _, _, "swipl -p")),
    assertion(\+ sub_string(Output, _, _, _, "Usage: ")),
    % nothing done: no file in the current folder, the demo's output as it was
    directory_files(D, Fs),
    assertion(subtract(Fs, ['.', '..'], [])),
    tree_state(Demo, After),
    assertion(After == Before).

test(help_wins_over_other_arguments, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    front_end(D, [classify, '--out', made, '--help'], S1, O1, _),
    assertion(S1 == 0),
    assertion(sub_string(O1, _, _, _, "--theory PATH")),
    front_end(D, [learn, '--out', made, '--experiment', demo, '-h'], S2, _, _),
    assertion(S2 == 0),
    front_end(D, [segment, 'missing.png', '--camera', nosuch, '--help'], S3, _, E3),
    assertion(S3 == 0),
    assertion(E3 == ""),
    directory_file_path(D, made, Made),
    assertion(\+ exists_directory(Made)).

test(learn_help) :-
    fresh_dir(D),
    front_end(D, [learn, '--help'], 0, Output, _),
    remove_dir(D),
    assertion(sub_string(Output, _, _, _, "--neg-percent P")),
    assertion(\+ sub_string(Output, _, _, _, "neg_percent")),
    assertion(sub_string(Output, _, _, _, "--file-step N")),
    assertion(sub_string(Output, _, _, _, "--list")),
    % every spec of specs/ is named, not "config1 .. config5"
    checkout_root(Root),
    directory_file_path(Root, 'specs/*.b', Pattern),
    expand_file_name(Pattern, Specs),
    length(Specs, N),
    assertion(N > 5),
    forall(member(F, Specs),
           ( file_base_name(F, B), file_name_extension(Name, _, B),
             assertion(sub_atom(Output, _, _, _, Name)) )),
    assertion(sub_string(Output, _, _, _, "config8")),
    assertion(\+ sub_string(Output, _, _, _, "config1 .. config5")).

test(unknown_option, [setup(fresh_dir(D)), cleanup(remove_dir(D)),
                      forall(( verb_args(Verb, Args0),
                               \+ memberchk(Verb, [shell, test, bench]),
                               (   Verb == 'label manual' -> Args = [label, auto]
                               ;   Args = Args0
                               ) ))]) :-
    append(Args, ['--no-such-option'], Argv),
    front_end(D, Argv, Status, Output, Errors),
    assertion(Status == 2),
    assertion(sub_string(Errors, _, _, _, "--no-such-option")),
    assertion(sub_string(Errors, _, _, _, "usage: ./plocrl")),
    assertion(Output == "").

% A verb that takes options only names the arguments it does not take,
% with its usage, exit 2 (cli_options/3).
test(unexpected_arguments, [setup(fresh_dir(D)), cleanup(remove_dir(D)),
                            forall(member(Verb, [learn, ablation, protocol, cache]))]) :-
    front_end(D, [Verb, stray, words], Status, Output, Errors),
    assertion(Status == 2),
    format(string(Expected), "plocrl ~w: unexpected arguments [stray,words]~nusage: ./plocrl ~w", [Verb, Verb]),
    assertion(sub_string(Errors, 0, _, _, Expected)),
    assertion(Output == "").

test(bad_command_line_creates_nothing, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    front_end(D, [classify, '--theory', 'th.pl', '--out', made, '--bogus', 'x.png'], S1, _, E1),
    assertion(S1 == 2),
    assertion(sub_string(E1, _, _, _, "--bogus")),
    front_end(D, [label, auto, '--out', made, '--bogus'], S2, _, _),
    assertion(S2 == 2),
    front_end(D, [learn, '--experiment', demo, '--out', made, '--bogus'], S3, _, _),
    assertion(S3 == 2),
    directory_files(D, Fs),
    assertion(subtract(Fs, ['.', '..'], [])).

test(unknown_benchmark, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    front_end(D, [bench, nosuch], Status, _, Errors),
    assertion(Status == 2),
    assertion(sub_string(Errors, _, _, _, "unknown benchmark 'nosuch'")),
    assertion(sub_string(Errors, _, _, _, "usage: ./plocrl bench NAME")).

test(bare_learn_says_what_to_give, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    front_end(D, [learn], Status, _, Errors),
    assertion(Status == 2),
    assertion(sub_string(Errors, _, _, _, "--data DIR, --experiment NAME or --dataset NAME")),
    assertion(sub_string(Errors, _, _, _, "usage: ./plocrl learn")),
    assertion(\+ sub_string(Errors, _, _, _, "does not exist")).

test(learn_list, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    front_end(D, [learn, '--list'], Status, Output, _),
    assertion(Status == 0),
    split_string(Output, "\n", "", Lines),
    % an experiment, a dataset and a spec, each with its description
    assertion(line_with(Lines, "  recommended ", "The recommended configuration")),
    assertion(line_with(Lines, "  stairs_angle ", "(experiments/stairs.pl)")),
    assertion(line_with(Lines, "  uw_objects ", "The UW RGB-D layout")),
    assertion(line_with(Lines, "  sim_rescue ", "(experiments/stairs.pl)")),
    assertion(line_with(Lines, "  config5 ", "configuration 5: both substitutions of 3 and 4")),
    assertion(line_with(Lines, "  tree9 ", "multi-class tree")),
    % the three sections, in order
    once(sub_string(Output, E, _, _, "experiments (./plocrl learn --experiment NAME")),
    once(sub_string(Output, S, _, _, "datasets (./plocrl learn --dataset NAME")),
    once(sub_string(Output, P, _, _, "specs (--spec NAME")),
    assertion(( E < S, S < P )).

test(learn_list_of_a_users_file, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    directory_file_path(D, 'my.pl', F),
    setup_call_cleanup(open(F, write, S),
                       format(S, "% My own experiment. More words.~nexperiment(mine, [dataset(uw_objects_embedded)]).~n", []),
                       close(S)),
    front_end(D, [learn, '--list', '--experiments', 'my.pl'], Status, Output, _),
    assertion(Status == 0),
    split_string(Output, "\n", "", Lines),
    format(string(Where), "My own experiment. (~w)", [F]),
    assertion(line_with(Lines, "  mine ", Where)),
    assertion(line_with(Lines, "  demo ", "The demo")).

line_with(Lines, Start, Text) :-
    member(L, Lines),
    sub_string(L, 0, _, _, Start),
    sub_string(L, _, _, _, Text), !.

%   learn --out myrun and report myrun from a folder outside the checkout:
%   both in that folder. A tiny real experiment, one job.
test(relative_out_and_report_dir, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    checkout_root(Root),
    directory_file_path(Root, 'tests/prolog/fixtures_runner/experiments.pl', Defs),
    front_end(D, [learn, '--experiments', Defs, '--experiment', tiny, '--out', myrun,
                  '--max-jobs', '1', '--threads', '1', '--quiet'], S1, _, E1),
    assertion(S1 == 0),
    directory_file_path(D, 'myrun/experiment.pl', Meaning),
    assertion(exists_file(Meaning)),
    directory_file_path(Root, myrun, InCheckout),
    assertion(\+ exists_directory(InCheckout)),
    assertion(\+ sub_string(E1, _, _, _, "ERROR")),
    front_end(D, [report, myrun, '--no-pictures'], S2, O2, _),
    assertion(S2 == 0),
    directory_file_path(D, 'myrun/report.html', Page),
    assertion(exists_file(Page)),
    assertion(sub_string(O2, _, _, _, Page)),
    assertion(sub_string(O2, _, _, _, "1 results")),
    % a folder that is not there: the error names it as resolved
    front_end(D, [report, nowhere], S3, _, E3),
    assertion(S3 == 2),
    directory_file_path(D, nowhere, Nowhere),
    assertion(sub_string(E3, _, _, _, Nowhere)),
    % a folder of another experiment: not resumed, and the way out is named
    read_file_to_string(Meaning, MeaningText, []),
    front_end(D, [learn, '--experiments', Defs, '--experiment', tiny_kfold, '--out', myrun,
                  '--max-jobs', '1', '--quiet'], S4, _, E4),
    assertion(S4 == 2),
    assertion(sub_string(E4, _, _, _, "holds another experiment's results")),
    assertion(sub_string(E4, _, _, _, "--fresh")),
    assertion(\+ sub_string(E4, _, _, _, "permission_error")),
    % and nothing of it was touched
    read_file_to_string(Meaning, MeaningText2, []),
    assertion(MeaningText2 == MeaningText).

%   An up-to-date build says nothing (ninja's "Re-checking globbed
%   directories..." and "no work to do." are dropped). The one test that
%   lets the front end build: ctest runs on a finished build.
test(up_to_date_build_is_quiet, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    front_end(D, [build], ['PLOCRL_NO_BUILD'=''], Status, Output, Errors),
    assertion(Status == 0),
    assertion(\+ sub_string(Errors, _, _, _, "Re-checking globbed directories")),
    assertion(\+ sub_string(Errors, _, _, _, "no work to do")),
    assertion(Output == "").

:- end_tests(cli).
