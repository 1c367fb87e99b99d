:- module(test_cache_verb, [test_cache_verb/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(filesex)).
:- use_module(library(readutil)).
:- use_module(front_end, [front_end/6, checkout_root/1]).

/** <module> End-to-end tests of `./plocrl cache --info | --clear`

A temporary cache folder (PLOCRL_CACHE) is filled by segmenting two real
frames of the embedded data in `./plocrl shell`, beside a file that is not
plocrl's. `cache --info` prints that folder, the number of cache files and
their size as the folder holds them; `cache --clear` removes exactly the
cache files. The user's own cache is never touched.
*/

test_cache_verb :-
    run_tests([cache_verb]).

fresh_dir(D) :- tmp_file(plocrl_cache_verb, D), make_directory(D).
remove_dir(D) :- catch(delete_directory_and_contents(D), _, true).

%   Segments two embedded frames with the disk cache in Cache.
fill_cache(Cwd, Cache) :-
    checkout_root(Root),
    directory_file_path(Root, 'data/uw-objects/ball/ball_1/ball_1_1_15_depthcrop.png', F1),
    directory_file_path(Root, 'data/uw-objects/ball/ball_1/ball_1_1_25_depthcrop.png', F2),
    format(atom(Goal), 'forall(member(F, [~q, ~q]), ( scene_open(F, S, [camera(kinect), min_region_base(10)]), segment(S, _) ))',
           [F1, F2]),
    front_end(Cwd, [shell, '-g', Goal, '-t', halt], ['PLOCRL_CACHE'=Cache], Status, _, Errors),
    assertion(Status == 0),
    assertion(\+ sub_string(Errors, _, _, _, "ERROR")).

cache_files(Dir, Files, Bytes) :-
    directory_files(Dir, Names),
    include([N]>>file_name_extension(_, plseg, N), Names, Files),
    foldl([N, B0, B]>>( directory_file_path(Dir, N, P), size_file(P, S), B is B0 + S ),
          Files, 0, Bytes).

:- begin_tests(cache_verb).

test(info_and_clear, [setup(( fresh_dir(D), fresh_dir(Cache) )),
                      cleanup(( remove_dir(D), remove_dir(Cache) ))]) :-
    directory_file_path(Cache, 'notes.txt', Notes),
    setup_call_cleanup(open(Notes, write, S), format(S, "not plocrl's~n", []), close(S)),
    fill_cache(D, Cache),
    cache_files(Cache, Files, Bytes),
    length(Files, N),
    assertion(N == 2),                  % one file per frame and parameter set
    assertion(Bytes > 1000),
    front_end(D, [cache, '--info'], ['PLOCRL_CACHE'=Cache], S1, O1, _),
    assertion(S1 == 0),
    format(string(FolderLine), "folder: ~w~n", [Cache]),
    format(string(FilesLine), "files: ~d~n", [N]),
    format(string(BytesText), "(~d bytes)", [Bytes]),
    assertion(sub_string(O1, _, _, _, FolderLine)),
    assertion(sub_string(O1, _, _, _, FilesLine)),
    assertion(sub_string(O1, _, _, _, BytesText)),
    front_end(D, [cache, '--clear'], ['PLOCRL_CACHE'=Cache], S2, O2, _),
    assertion(S2 == 0),
    format(string(Removed), "removed ~d cache files", [N]),
    assertion(sub_string(O2, _, _, _, Removed)),
    directory_files(Cache, Left0),
    subtract(Left0, ['.', '..'], Left),
    assertion(Left == ['notes.txt']),
    front_end(D, [cache, '--info'], ['PLOCRL_CACHE'=Cache], 0, O3, _),
    assertion(sub_string(O3, _, _, _, "files: 0\n")),
    assertion(sub_string(O3, _, _, _, "(0 bytes)")).

%   Without PLOCRL_CACHE the cache is ~/.cache/plocrl: a HOME of the
%   test's own.
test(default_folder, [setup(fresh_dir(Home)), cleanup(remove_dir(Home))]) :-
    front_end(Home, [cache, '--info'], ['HOME'=Home, 'PLOCRL_CACHE'=''], 0, O, _),
    directory_file_path(Home, '.cache/plocrl', Dir),
    format(string(FolderLine), "folder: ~w~n", [Dir]),
    assertion(sub_string(O, _, _, _, FolderLine)),
    assertion(sub_string(O, _, _, _, "files: 0\n")).

test(one_of_info_and_clear, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    front_end(D, [cache], ['PLOCRL_CACHE'=D], S1, _, E1),
    assertion(S1 == 2),
    assertion(sub_string(E1, _, _, _, "give one of --info and --clear")),
    assertion(sub_string(E1, _, _, _, "usage: ./plocrl cache --info | --clear")).

:- end_tests(cache_verb).
