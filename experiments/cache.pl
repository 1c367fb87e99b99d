% ./plocrl cache --info | --clear: the disk cache of segmentations
% (library(plocrl/cache)). --info prints its folder, how many cache files
% it holds and their size; --clear removes the cache files (*.plseg and
% their temporary files) and nothing else, so a PLOCRL_CACHE pointed at a
% folder with other files in it loses none of them.
:- use_module(library(main)).
:- use_module(library(option)).
:- use_module(library(lists), [member/2, sum_list/2]).
:- use_module(library(apply), [include/3, maplist/3]).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/cli), [cli_options/3, cli_usage_error/3]).

:- initialization(main, main).

opt_type(info, info, boolean).
opt_type(clear, clear, boolean).

opt_help(help(usage), " --info | --clear").
opt_help(help(header), "The disk cache of segmentations: $PLOCRL_CACHE, default ~/.cache/plocrl.\nEvery segmented frame and parameter set is one file, so a second process\nstarts warm; nothing bounds it (clear it when it is too big).").
opt_help(info, "print the folder, the number of cache files and their size").
opt_help(clear, "remove the cache files (only plocrl's *.plseg files)").

main(Argv) :-
    cli_options(cache, Argv, Opts),
    (   option(info(true), Opts), \+ option(clear(true), Opts) -> info
    ;   option(clear(true), Opts), \+ option(info(true), Opts) -> clear
    ;   cli_usage_error(cache, user, "give one of --info and --clear")
    ).

info :-
    cache_folder(Dir),
    cache_files(Dir, Files, Bytes),
    length(Files, N),
    format("folder: ~w~n", [Dir]),
    (   exists_directory(Dir) -> true ; format("(the folder does not exist yet)~n") ),
    format("files: ~d~n", [N]),
    size_text(Bytes, Text),
    format("size: ~w (~d bytes)~n", [Text, Bytes]).

clear :-
    cache_folder(Dir),
    cache_files(Dir, _, Bytes),
    plocrl_clear_disk_cache(Removed),
    size_text(Bytes, Text),
    format("removed ~d cache files (~w) from ~w~n", [Removed, Text, Dir]).

cache_folder(Dir) :-
    plocrl_cache_dir(Dir0),
    (   Dir0 == ''
    ->  format(user_error, "plocrl cache: the disk cache is off~n", []), halt(1)
    ;   absolute_file_name(Dir0, Dir)
    ).

%   The cache's own files, as plocrl_clear_disk_cache/1 recognises them.
cache_files(Dir, Files, Bytes) :-
    (   exists_directory(Dir)
    ->  directory_files(Dir, Names),
        include(cache_file_name, Names, Ours),
        maplist(directory_file_path(Dir), Ours, Files),
        maplist(size_file, Files, Sizes),
        sum_list(Sizes, Bytes)
    ;   Files = [], Bytes = 0
    ).

cache_file_name(Name) :-
    (   file_name_extension(_, plseg, Name)
    ;   sub_atom(Name, _, _, _, '.plseg.tmp.')
    ), !.

size_text(Bytes, Text) :-
    (   Bytes >= 1 << 30 -> V is Bytes / (1 << 30), U = 'GiB'
    ;   Bytes >= 1 << 20 -> V is Bytes / (1 << 20), U = 'MiB'
    ;   Bytes >= 1 << 10 -> V is Bytes / (1 << 10), U = 'KiB'
    ;   V = Bytes, U = bytes
    ),
    (   U == bytes -> format(atom(Text), "~d bytes", [V])
    ;   format(atom(Text), "~1f ~w", [V, U])
    ).
