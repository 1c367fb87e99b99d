:- module(test_pack, [test_pack/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module(library(readutil), [read_stream_to_codes/2, read_line_to_string/2]).
:- use_module(library(filesex), [directory_file_path/3, make_directory_path/1,
                                 copy_file/2, delete_directory_and_contents/1]).
:- use_module(front_end, [checkout_root/1]).

/** <module> plocrl as a SWI-Prolog pack, installed the SWI-Prolog way

The checkout's tracked files (git ls-files, the working tree's content;
all files but build/ and out/ when it is no git checkout) are copied to a
fresh folder, and a fresh swipl installs them with pack_install/2 into a
temporary pack folder: that runs the pack's CMake build (PLOCRL_PACK:
the foreign libraries only, into the pack's lib/<arch>). Another fresh
swipl then attaches the pack folder and, with nothing else on its paths,
loads library(plocrl) and library(aleph) and runs a query on a real
uw-objects crop, then loads the experiment scaffolding by its path
(plocrl_experiments(protocol)) and applies the protocol's choice rule.
The folders are made inside the build folder, so that a compiler cache
sees the same relative paths as the build's own.
*/

test_pack :-
    run_tests([pack]).

build_dir(Build) :-
    absolute_file_name(foreign(plocrl4pl), Lib, [file_type(executable), access(read)]),
    file_directory_name(Lib, LibDir),
    file_directory_name(LibDir, Build).

% Relative paths of the files to ship.
checkout_files(Root, Files) :-
    directory_file_path(Root, '.git', Git),
    (   exists_directory(Git) ; exists_file(Git) ), !,
    process_create(path(git), ['ls-files', '--cached', '--others', '--exclude-standard', '-z'],
                   [cwd(Root), stdout(pipe(S))]),
    read_stream_to_codes(S, Codes), close(S),
    atom_codes(A, Codes),
    atomic_list_concat(Parts, '\0', A),
    exclude(==(''), Parts, Files0),
    include([F]>>( directory_file_path(Root, F, P), exists_file(P) ), Files0, Files).
checkout_files(Root, Files) :-
    findall(F, walk(Root, '', F), Files).

walk(Dir, Rel, F) :-
    directory_files(Dir, Es),
    member(E, Es),
    \+ memberchk(E, ['.', '..', build, out, '.git']),
    directory_file_path(Dir, E, P),
    ( Rel == '' -> R = E ; atomic_list_concat([Rel, E], '/', R) ),
    (   exists_directory(P) -> walk(P, R, F) ; F = R ).

copy_checkout(Root, To) :-
    checkout_files(Root, Files),
    forall(member(F, Files),
           ( directory_file_path(Root, F, Src),
             directory_file_path(To, F, Dst),
             file_directory_name(Dst, D), make_directory_path(D),
             copy_file(Src, Dst) )).

swipl(Args, Cwd, Status, Output) :-
    tmp_file(pack_err, ErrFile),
    setup_call_cleanup(open(ErrFile, write, Err),
                       ( process_create(path(swipl), Args,
                                        [cwd(Cwd), stdout(pipe(Out)), stderr(stream(Err)), process(Pid)]),
                         read_stream_to_codes(Out, OC), close(Out),
                         process_wait(Pid, Status) ),
                       close(Err)),
    read_file_to_string(ErrFile, ES, []),
    delete_file(ErrFile),
    string_codes(OS, OC),
    string_concat(OS, ES, Output).

:- begin_tests(pack, [setup(start), cleanup(stop)]).

:- dynamic top/1.

start :-
    build_dir(Build),
    directory_file_path(Build, pack_test, Top),
    catch(delete_directory_and_contents(Top), _, true),
    make_directory_path(Top),
    assertz(top(Top)).

stop :-
    (   retract(top(Top)) -> catch(delete_directory_and_contents(Top), _, true) ; true ).

test(install_and_query) :-
    top(Top),
    checkout_root(Root),
    directory_file_path(Top, src, Src),
    copy_checkout(Root, Src),
    directory_file_path(Top, packs, Packs),
    make_directory(Packs),
    uri_file_name(SrcUrl, Src),
    format(atom(Install),
           "pack_install(~q, [package_directory(~q), interactive(false), inquiry(false), silent(true), test(false)])",
           [SrcUrl, Packs]),
    swipl(['-q', '-g', Install, '-t', halt], Top, S1, O1),
    (   S1 == exit(0) -> true ; format(user_error, "~s~n", [O1]), fail ),
    current_prolog_flag(arch, Arch),
    format(atom(LibDir), '~w/plocrl/lib/~w', [Packs, Arch]),
    directory_file_path(LibDir, 'plocrl4pl.so', P4), assertion(exists_file(P4)),
    directory_file_path(LibDir, 'aleph4pl.so', A4), assertion(exists_file(A4)),
    % a fresh swipl with only the pack folder: a real crop, its regions, a bin
    directory_file_path(Root, 'data/uw-objects/ball/ball_1/ball_1_1_15_depthcrop.png', Crop),
    format(atom(Query),
           "attach_packs(~q, []), use_module(library(plocrl)), use_module(library(aleph)), scene_open(~q, S, []), scene_region_count(S, N), obb_ratio12(r(ball_1_1_15, 1), B), module_property(plocrl, file(F)), format('~~w|~~w|~~w~~n', [N, B, F]), aleph_set(i, 2), aleph_setting(i, I), format('i=~~w~~n', [I]), use_module(library(plocrl/experiments_path)), use_module(plocrl_experiments(protocol)), protocol_choose([x-89.5, y-90.0, z-85.0], 1.0, C), module_property(plocrl_protocol, file(PF)), format('~~w|~~w~~n', [C, PF])",
           [Packs, Crop]),
    swipl(['-q', '-g', Query, '-t', halt], Top, S2, O2),
    (   S2 == exit(0) -> true ; format(user_error, "~s~n", [O2]), fail ),
    split_string(O2, "\n", " ", [Line, ILine, PLine|_]),
    split_string(Line, "|", "", [NS, Bin, File]),
    number_string(N, NS),
    assertion(N > 1),
    assertion(sub_string(Bin, _, _, _, "0.25")),
    assertion(sub_string(File, 0, _, _, Packs)),
    assertion(ILine == "i=2"),
    % the experiment scaffolding loads from the pack too, by its path
    split_string(PLine, "|", "", [Chosen, PFile]),
    assertion(Chosen == "x"),
    assertion(sub_string(PFile, 0, _, _, Packs)),
    assertion(sub_string(PFile, _, _, 0, "/experiments/lib/protocol.pl")).

:- end_tests(pack).
