:- module(plocrl_cache,
          [ plocrl_set_cache_size/1,    % +Scenes
            plocrl_flush_cache/0,
            plocrl_cache_statistics/1,  % -Stats
            plocrl_cache_statistic/2,   % ?Name, -Value
            plocrl_reset_cache_statistics/0,
            plocrl_set_cache_dir/1,     % +Dir
            plocrl_cache_dir/1,         % -Dir
            plocrl_disable_disk_cache/0,
            plocrl_clear_disk_cache/0,
            plocrl_clear_disk_cache/1   % -Removed
          ]).
:- autoload(library(error), [must_be/2]).
:- autoload(library(lists), [member/2, selectchk/4]).
:- use_module(scenes_native,
              [ cache_set_size_native/1, cache_flush_native/0,
                cache_statistics_native/1, cache_reset_statistics_native/0,
                cache_set_dir_native/1, cache_dir_native/1,
                cache_clear_disk_native/1
              ]).
:- use_module(features_native,
              [remembered_scene_hits_native/1, remembered_scene_hits_reset_native/0]).
:- use_module(support_native, [support_cache_flush_native/0]).
:- use_module(curved_native, [curved_flush_native/0]).
:- use_module(adjacency_native, [adjacency_flush_native/0]).

/** <module> Cache: the scene caches, visible and flushable

Segmented scenes are kept in memory, at most a given number of scenes
(default 256, or $PLOCRL_CACHE_SIZE) with the least recently used
evicted first, together with the features computed so far for them.
Segmentations are also written to a disk cache folder ($PLOCRL_CACHE,
default ~/.cache/plocrl), keyed by the content of the frame (and its loc
and mask files), every segmentation parameter and the foreign library
build, so that another process, or this one after a flush, starts warm.
Cache files are written atomically; a corrupt one is ignored and
rewritten. All of it is safe to use from several threads.
*/

%!  plocrl_set_cache_size(+Scenes) is det.
%
%   Keeps at most Scenes scenes in memory, evicting the least recently
%   used ones now if there are more.
%
%   @error type_error(positive_integer, Scenes) unless Scenes >= 1.

:- det(plocrl_set_cache_size/1).

plocrl_set_cache_size(Scenes) :-
    must_be(positive_integer, Scenes),
    cache_set_size_native(Scenes).

%!  plocrl_flush_cache is det.
%
%   The one flush of library(plocrl): drops every scene and everything
%   computed for it from memory (features, support, curved primitives,
%   adjacency tables) and every cache a library module registers with
%   the hook flush_hook/0 (the decision's clause proofs); not the disk
%   cache, not the registry. Tests call it in their setup so that order
%   never matters.

:- det(plocrl_flush_cache/0).
:- multifile flush_hook/0.

plocrl_flush_cache :-
    cache_flush_native,
    support_cache_flush_native,
    curved_flush_native,
    adjacency_flush_native,
    forall(clause(flush_hook, Body), once(Body)).

%!  plocrl_cache_statistics(-Stats) is det.
%
%   Stats is a list of Name(Value) counters since the start or the last
%   plocrl_reset_cache_statistics/0:
%
%     - capacity, scenes_in_memory, registered: sizes now
%     - hits, misses: scene lookups that found the scene loaded / had to
%       load it
%     - disk_hits, disk_misses, disk_corrupt, disk_writes,
%       disk_write_failures: the disk cache
%     - loads: segmentations run; segment_ms: their total wall time
%     - evictions: scenes evicted from memory
%     - curved_disk_hits, curved_writes: disk hits that held the scene's
%       curved summary (library(plocrl/curved)), files written again with
%       one
%     - regions_computed, pairs_computed, directional_computed,
%       sets_computed: features computed (regions, unordered pairs,
%       per-scene directional tables, region sets)
%
%   ==
%   ?- plocrl_cache_statistics(S).
%   S = [capacity(256), scenes_in_memory(1), registered(1), hits(3),
%        misses(1), disk_hits(1), disk_misses(0), disk_corrupt(0), ...].
%   ==

plocrl_cache_statistics(Stats) :-
    cache_statistics_native(Stats0),
    remembered_scene_hits_native(Remembered),
    (   selectchk(hits(H0), Stats0, hits(H), Stats)
    ->  H is H0 + Remembered
    ;   Stats = Stats0
    ).

%!  plocrl_cache_statistic(?Name, -Value) is nondet.
%
%   Value is the counter Name of plocrl_cache_statistics/1;
%   deterministic for a bound Name.

plocrl_cache_statistic(Name, Value) :-
    plocrl_cache_statistics(Stats),
    (   atom(Name)
    ->  Stat =.. [Name, Value0],
        memberchk(Stat, Stats),
        Value = Value0
    ;   member(Stat, Stats),
        Stat =.. [Name, Value]
    ).

%!  plocrl_reset_cache_statistics is det.
%
%   Sets the counters to zero (the caches keep their content).

:- det(plocrl_reset_cache_statistics/0).

plocrl_reset_cache_statistics :-
    cache_reset_statistics_native,
    remembered_scene_hits_reset_native.

%!  plocrl_set_cache_dir(+Dir) is det.
%
%   Uses Dir (created when first written) as the disk cache folder.

:- det(plocrl_set_cache_dir/1).

plocrl_set_cache_dir(Dir) :-
    must_be(atomic, Dir),
    absolute_file_name(Dir, Abs),
    cache_set_dir_native(Abs).

%!  plocrl_cache_dir(-Dir) is det.
%
%   Dir is the disk cache folder, '' when the disk cache is off.

plocrl_cache_dir(Dir) :-
    cache_dir_native(Dir).

%!  plocrl_disable_disk_cache is det.
%
%   Turns the disk cache off for this process (plocrl_set_cache_dir/1
%   turns it on again).

:- det(plocrl_disable_disk_cache/0).

plocrl_disable_disk_cache :-
    cache_set_dir_native('').

%!  plocrl_clear_disk_cache is det.
%!  plocrl_clear_disk_cache(-Removed) is det.
%
%   Deletes the cache files (`*.plseg`) of the disk cache folder; Removed
%   is how many.

plocrl_clear_disk_cache :-
    plocrl_clear_disk_cache(_).

plocrl_clear_disk_cache(Removed) :-
    cache_clear_disk_native(Removed).

%@ ?- scene_open('data/uw-scenes/table_1/table_1_60_depth.png', _, []),
%@    plocrl_reset_cache_statistics, plocrl_flush_cache,
%@    segment(table_1_60, _),
%@    plocrl_cache_statistic(misses, M), plocrl_cache_statistic(loads, L).
%@ M = 1, L = 0.          % a miss in memory, read from the disk cache
