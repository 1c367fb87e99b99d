:- module(bench_support,
          [ bench_fresh_cache/1,        % -Dir
            bench_data_dir/1,           % -Dir
            bench_scene/3,              % +Relative, +Options, -Scene
            cpu_seconds/2               % :Goal, -Seconds
          ]).
:- use_module(library(plocrl), [plocrl_set_cache_dir/1, scene_open/3, scene_id/2]).

:- meta_predicate cpu_seconds(0, -).

/** <module> What the Prolog benches share

A bench measures from a cold disk cache of its own, reads the real data
of ../shared/data (or $PLOCRL_SHARED/data) and times goals in CPU
seconds.
*/

%!  bench_fresh_cache(-Dir) is det.
%
%   Makes an empty temporary folder Dir and sets it as the disk cache of
%   segmentations, so that no earlier run's entries are timed.
bench_fresh_cache(Dir) :-
    tmp_file(bench_cache, Dir),
    make_directory(Dir),
    plocrl_set_cache_dir(Dir).

%!  bench_data_dir(-Dir) is det.
%
%   The real data: $PLOCRL_SHARED/data, else ../shared/data of the
%   current folder (the checkout's).
bench_data_dir(Dir) :-
    (   getenv('PLOCRL_SHARED', Shared) -> true ; Shared = '../shared' ),
    atom_concat(Shared, '/data', Dir).

%!  bench_scene(+Relative, +Options, -Scene) is det.
%
%   Opens the frame Relative of the real data (bench_data_dir/1) with
%   scene_open/3's Options; Scene is its id.
bench_scene(Relative, Options, Scene) :-
    bench_data_dir(Data),
    atomic_list_concat([Data, /, Relative], File),
    scene_open(File, S0, Options),
    scene_id(S0, Scene).

%!  cpu_seconds(:Goal, -Seconds) is semidet.
%
%   Calls Goal once; Seconds is the CPU time it took.
cpu_seconds(Goal, T) :-
    statistics(cputime, T0),
    call(Goal),
    statistics(cputime, T1),
    T is T1 - T0.
