% ./plocrl label: write ALEPH's X.f and X.n example files (class(X, RegionSet)
% facts) from segmented depth frames.
%
%   ./plocrl label manual --out DIR [--class X --regions 3,1,4 --min K --max M]
%                         [SCENE OPTIONS] FILE
%       Segments FILE and writes DIR/<id>_regions.png (every region in its
%       legend colour with its number) and lists the
%       regions. The user names the object's class and its regions in order,
%       and the minimum and maximum region-set size (report 8.3); every
%       contiguous run of the named regions whose length lies in that range
%       becomes an example. Without --class/--regions/--min/--max, each
%       is asked for on the terminal. The examples are kept in
%       DIR/examples.pl (labelling the same frame and class again replaces
%       them), the frames in DIR/scenes.pl (a scene manifest), and every
%       class's DIR/X.f and DIR/X.n are rewritten from all of them: X's
%       examples positive, the other classes' negative. Each X.f and X.n
%       opens with `:- load_scene_manifest('DIR/scenes.pl').`, which the
%       ILP engine's read_all/1 runs, so the files are ready to learn from.
%       A frame whose scene id is that of another frame already in DIR (the
%       same name in another folder) is refused before anything is written.
%
%   ./plocrl label auto --out DIR (--dataset NAME [--datasets FILE] | FOLDER
%                       [--pattern GLOB] [--file-step S]) [SCENE OPTIONS] [--allow-empty]
%       Automatic labelling (report 8.3) of single-object frames:
%       FOLDER/<class>/<pdis>/<files> (or a dataset of experiments/datasets.pl);
%       all regions of a frame form one example of its class. Writes
%       DIR/scenes.pl, DIR/examples.pl and DIR/X.f, DIR/X.n for every class.
%       A frame with no regions would give an example with an empty region
%       set, which nothing can learn from: each is named, and nothing is
%       written, unless --allow-empty keeps them.
%
%   SCENE OPTIONS: --camera NAME, --step N, --min-region-base N,
%   --preset default|kinect_far, --normal-radius N; they replace a
%   dataset's own. Without --min-region-base a crop gets 10 and a full
%   frame 175 (library(plocrl/scenes)), said once per run.

:- use_module(library(plocrl/cli), [cli_help_exit/2, cli_usage_halt/3]).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/labelling)).
:- use_module(library(plocrl/label_store)).
:- use_module(library(plocrl/dataset)).
:- use_module(library(plocrl/render), [scene_picture/3]).
:- use_module(library(lists), [append/3, append/2, member/2, nth1/3]).
:- use_module(library(apply), [maplist/3, exclude/3, include/3, foldl/4]).
:- use_module(library(readutil), [read_line_to_string/2]).

:- initialization(main, main).

main :-
    current_prolog_flag(argv, Argv),
    cli_help_exit(Argv, usage_text),
    catch(run(Argv), E, fail_with(E)).

run(['manual'|Args]) :- !,
    parse(Args, [], Opts, Files),
    (   Files = [File] -> true ; usage("label manual takes one FILE") ),
    out_dir(Opts, Dir),
    label_manual(File, Dir, Opts).
run(['auto'|Args]) :- !,
    parse(Args, [], Opts, Folders),
    out_dir(Opts, Dir),
    label_auto(Folders, Dir, Opts).
run([A|_]) :-
    sub_atom(A, 0, _, _, '-'), !,
    format(string(M), "unknown option ~w (the first argument is manual or auto)", [A]),
    usage(M).
run(_) :-
    usage("the first argument is manual or auto").

usage(Msg) :-
    cli_usage_halt(label, usage_text, Msg).

usage_text(S) :-
    format(S, "usage: ./plocrl label manual --out DIR [--class X --regions N,N,... --min K --max M]~n", []),
    format(S, "                             [SCENE OPTIONS] FILE~n", []),
    format(S, "       ./plocrl label auto --out DIR (--dataset NAME [--datasets FILE] | FOLDER~n", []),
    format(S, "                           [--pattern GLOB] [--file-step S]) [SCENE OPTIONS] [--allow-empty]~n", []),
    format(S, "scene options: [--camera kinect|xtion|sr3000] [--step N] [--min-region-base N]~n", []),
    format(S, "               [--preset default|kinect_far] [--normal-radius N]~n", []),
    format(S, "~nWrites ALEPH's example files DIR/X.f and DIR/X.n (class(X, RegionSet) facts),~n", []),
    format(S, "DIR/examples.pl and the scene manifest DIR/scenes.pl from segmented frames:~n", []),
    format(S, "manual names the object's regions of one frame, auto takes all regions of~n", []),
    format(S, "each frame of FOLDER/<class>/<pdis>/ as one example of its class.~n", []),
    format(S, "  --help, -h  this text~n", []).

fail_with(E) :-
    message_text(E, Text),
    format(user_error, "plocrl label: ~s~n", [Text]),
    halt(1).

message_text(E, Codes) :-
    (   catch('$messages':translate_message(E, Lines, []), _, fail)
    ->  with_output_to(codes(Codes0), print_message_lines(current_output, '', Lines)),
        exclude(==(0'\n), Codes0, Codes)
    ;   format(codes(Codes), "~q", [E])
    ).

                 /*******************************
                 *           ARGUMENTS          *
                 *******************************/

parse([], Opts, Opts, []).
parse(['--allow-empty'|Rest], Opts0, Opts, Files) :- !,
    parse(Rest, [allow_empty(true)|Opts0], Opts, Files).
parse([Flag, Value|Rest], Opts0, Opts, Files) :-
    flag_option(Flag, Value, Opt), !,
    parse(Rest, [Opt|Opts0], Opts, Files).
parse([Flag|_], _, _, _) :-
    sub_atom(Flag, 0, _, _, '--'), !,
    format(string(M), "unknown option ~w (or a missing value)", [Flag]),
    usage(M).
parse([File|Rest], Opts0, Opts, [File|Files]) :-
    parse(Rest, Opts0, Opts, Files).

flag_option('--out', V, out(V)).
flag_option('--class', V, class(V)).
flag_option('--regions', V, regions(Ns)) :-
    split_string(V, ", ", ", ", Parts0),
    exclude(==(""), Parts0, Parts),
    maplist([S, N]>>positive(S, N), Parts, Ns).
flag_option('--min', V, min(N)) :- positive(V, N).
flag_option('--max', V, max(N)) :- positive(V, N).
flag_option('--camera', V, camera(V)).
flag_option('--step', V, step(N)) :- positive(V, N).
flag_option('--min-region-base', V, min_region_base(N)) :- positive(V, N).
flag_option('--preset', V, preset(V)).
flag_option('--normal-radius', V, normal_radius(N)) :- positive(V, N).
flag_option('--file-step', V, file_step(N)) :- positive(V, N).
flag_option('--pattern', V, pattern(V)).
flag_option('--dataset', V, dataset(V)).
flag_option('--datasets', V, datasets(V)).

positive(Text, N) :-
    (   catch(atom_number(Text, N), _, fail), integer(N), N > 0
    ->  true
    ;   format(string(M), "~w is not a positive integer", [Text]),
        usage(M)
    ).

out_dir(Opts, Dir) :-
    (   memberchk(out(Dir), Opts) -> true ; usage("--out DIR is required") ),
    make_directory_path(Dir).

scene_options(Opts, SOs) :-
    include([O]>>( O = camera(_) ; O = step(_) ; segmentation_option(O) ), Opts, SOs).

% The command line's options that go into a dataset's scene_options.
segmentation_option(min_region_base(_)).
segmentation_option(preset(_)).
segmentation_option(normal_radius(_)).

                 /*******************************
                 *            MANUAL            *
                 *******************************/

label_manual(File, Dir, Opts) :-
    scene_options(Opts, SOs),
    scene_open(File, Scene, SOs),
    scene_id(Scene, Id),
    id_of_no_other_frame(Dir, Id),
    scene_region_count(Scene, Count),
    findall(r(Id, N), between(1, Count, N), Regions),
    format(atom(Picture), '~w/~w_regions.png', [Dir, Id]),
    (   Count > 0 -> scene_picture(Scene, Picture, [outline(false)]) ; true ),
    format("~w: scene ~w, ~d regions; picture ~w~n", [File, Id, Count, Picture]),
    forall(nth1(N, Regions, R), describe_region(N, R)),
    (   Count =:= 0 -> format(user_error, "plocrl label: no regions to label~n", []), halt(1) ; true ),
    ask(class, Opts, "class name", Class0),
    atom_string(Class, Class0),
    ask(regions, Opts, "regions in order (e.g. 3,1,4)", Ns),
    forall(member(N, Ns),
           (   between(1, Count, N) -> true
           ;   format(string(M), "the scene has no region ~w (1..~d)", [N, Count]), usage(M)
           )),
    length(Ns, K),
    ask(min, Opts, "minimum region-set size", Min),
    ask(max, Opts, "maximum region-set size", Max),
    (   Min =< Max, Min =< K -> true
    ;   format(string(M), "need min =< max and min =< ~d (the regions named)", [K]), usage(M)
    ),
    maplist([N, r(Id, N)]>>true, Ns, Selected),
    manual_examples(Id, Class, Selected, Min, Max, New),
    length(New, NE),
    label_store_replace(Dir, Id, Class, New, Counts),
    say_counts(Dir, Counts),
    format("~d examples of ~w from regions ~w (sizes ~d..~d)~n", [NE, Class, Ns, Min, Max]).

describe_region(N, R) :-
    findall(F=V, ( member(F, [normal_spherical_theta, normal_spherical_phi, obb_ratio12, ch_ratio]),
                   call(F, R, V) ), Fs),
    findall(T, ( member(F=V, Fs), format(atom(T), '~w ~w', [F, V]) ), Ts),
    atomic_list_concat(Ts, ', ', Text),
    format("  region ~d: ~w~n", [N, Text]).

% A value from the command line, else asked on the terminal.
ask(Key, Opts, _, Value) :-
    Opt =.. [Key, Value],
    memberchk(Opt, Opts), !.
ask(Key, _, Prompt, Value) :-
    format(user_output, "~s: ", [Prompt]),
    flush_output(user_output),
    read_line_to_string(user_input, Line),
    (   Line == end_of_file -> usage("input ended") ; true ),
    normalize_space(string(Text), Line),
    answer(Key, Text, Value).

answer(class, "", _) :- !, usage("empty class name").
answer(class, Text, Text) :- !.
answer(regions, Text, Ns) :- !, flag_option('--regions', Text, regions(Ns)).
answer(_, Text, N) :- positive(Text, N).

                 /*******************************
                 *           AUTOMATIC          *
                 *******************************/

label_auto(Folders, Dir, Opts) :-
    auto_dataset(Folders, Opts, Dataset),
    dataset_scenes(Dataset, Scenes),
    length(Scenes, NS),
    format("~d frames~n", [NS]),
    forall(member(scene(Id, F, _, _, SOs), Scenes), scene_register(Id, F, SOs)),
    say_defaults(Scenes),
    findall(scene(Id, Class, Rs),
            ( member(scene(Id, _, Class, _, _), Scenes),
              scene_region_count(Id, Count),
              findall(r(Id, N), between(1, Count, N), Rs) ),
            Labelled),
    check_empty(Labelled, Opts),
    auto_examples(Labelled, Examples),
    label_store_add_scenes(Dir, Scenes),
    write_outputs(Dir, Examples).

% The minimum region base each kind of frame got without a
% --min-region-base or a dataset's own: one line per kind, once per run.
say_defaults(Scenes) :-
    findall(Id-SOs, member(scene(Id, _, _, _, SOs), Scenes), IdOptions),
    scene_input_defaults(IdOptions, Counts),
    forall(member(Count, Counts),
           ( message_text(plocrl(input_defaults([Count])), Text),
             format(user_error, "plocrl label: ~s~n", [Text]) )).

% A frame with no regions gives class(C, []): nothing to learn from and a
% sure miss when tested, so it is an error unless --allow-empty.
check_empty(Labelled, Opts) :-
    findall(Id-Class, member(scene(Id, Class, []), Labelled), Empty),
    length(Empty, NE),
    (   NE =:= 0
    ->  true
    ;   forall(member(Id-Class, Empty),
               format(user_error, "plocrl label: warning: frame ~w (~w) has no regions: its example has an empty region set~n",
                      [Id, Class])),
        (   memberchk(allow_empty(true), Opts)
        ->  format(user_error, "plocrl label: ~d examples with an empty region set kept (--allow-empty)~n", [NE])
        ;   format(user_error, "plocrl label: ~d frames have no regions; nothing written (a smaller --min-region-base may help; --allow-empty keeps them)~n", [NE]),
            halt(1)
        )
    ).

auto_dataset([], Opts, Dataset) :-
    memberchk(dataset(Name), Opts), !,
    (   memberchk(datasets(File), Opts) -> true
    ;   getenv('PLOCRL_ROOT', Root)             % set by the ./plocrl front end
    ->  directory_file_path(Root, 'experiments/datasets.pl', File)
    ;   File = 'experiments/datasets.pl'
    ),
    atom_string(NameA, Name),
    dataset(File, NameA, dataset(DN, DOs0)),
    % The command line's segmentation options replace the dataset's.
    foldl(cli_dataset_option, Opts, DOs0, DOs),
    Dataset = dataset(DN, DOs).
auto_dataset([Folder], Opts, dataset(cli, DOs)) :- !,
    absolute_file_name(Folder, Root, [file_type(directory), access(exist)]),
    (   memberchk(pattern(P), Opts) -> true ; P = '*_depthcrop.png' ),
    (   memberchk(file_step(S), Opts) -> true ; S = 1 ),
    (   memberchk(camera(C), Opts) -> true ; C = kinect ),
    (   memberchk(step(St), Opts) -> Cloud = [cloud_step(St)] ; Cloud = [] ),
    include(segmentation_option, Opts, SegOs),
    (   SegOs == [] -> More = [] ; More = [scene_options(SegOs)] ),
    (   sub_atom(P, _, _, _, depthcrop) -> Crop = [crop(640, 480)] ; Crop = [] ),
    append([[root(Root), pattern(P), file_step(S), camera(C), action(auto),
             companions([loc-'_loc.txt', mask-'_maskcrop.png', colour-'_crop.png'])],
            Cloud, Crop, More], DOs0),
    DOs = DOs0.
auto_dataset(_, _, _) :-
    usage("label auto takes one FOLDER, or --dataset NAME").

cli_dataset_option(camera(C), DOs0, DOs) :- !,
    replace_option(camera(C), DOs0, DOs).
cli_dataset_option(step(S), DOs0, DOs) :- !,
    exclude([O]>>( O = cloud_step(_) ; O = cloud_step(_, _) ), DOs0, DOs1),
    append(DOs1, [cloud_step(S)], DOs).
cli_dataset_option(O, DOs0, DOs) :-
    segmentation_option(O), !,
    (   memberchk(scene_options(SOs0), DOs0) -> true ; SOs0 = [] ),
    replace_option(O, SOs0, SOs),
    replace_option(scene_options(SOs), DOs0, DOs).
cli_dataset_option(_, DOs, DOs).

replace_option(O, Os0, Os) :-
    functor(O, N, A), functor(G, N, A),
    exclude(=(G), Os0, Os1),
    append(Os1, [O], Os).

                 /*******************************
                 *            OUTPUT            *
                 *******************************/

% A frame labelled into DIR whose scene id is that of another frame already
% there (the same name in another folder) would take over that frame's
% examples and picture: refused before anything is written.
id_of_no_other_frame(Dir, Id) :-
    scene_registered(Id, Path, _),
    label_store_scenes(Dir, Old),
    (   member(scene(Id, P0, _), Old),
        absolute_file_name(P0, A0, [relative_to(Dir)]),
        A0 \== Path
    ->  format(string(M), "~w and ~w (labelled in ~w before) have the same scene id ~w",
               [Path, A0, Dir, Id]),
        throw(error(permission_error(create, scene, Id), context(label_manual/3, M)))
    ;   true
    ).

% The folder's files (library(plocrl/label_store)), and what was written.
write_outputs(Dir, Examples) :-
    label_store_write(Dir, Examples, Counts),
    say_counts(Dir, Counts).

say_counts(Dir, Counts) :-
    forall(member(C-counts(NP, NN), Counts),
           format("~w/~w.f: ~d positives, ~w.n: ~d negatives~n", [Dir, C, NP, C, NN])).
