:- module(aleph_bottom_cache,
          [ cached_bottom/3         % +Example, :Saturate, -Bottom
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_group_cache, [background_tag/1]).

/** <module> The bottom cache: an example's bottom clause, across problems

The bottom clause of an example depends on the example, the background
(its predicates and type predicates), the modes, determinations,
commutative and lazy declarations, and the `i`, `maxbottom` and
`proof_inferences` settings; not on the other examples, unless the
target is recursive (its literals are proved from the positives). The
jobs of a learning run (one class against the others, trial after trial)
read the same background file and saturate many of the same seeds again:
each trial's training set shares most of its positives with the last.
So the bottom clauses are kept per thread, keyed by all of the above and
the example, while the problem comes from a file (the group cache's tag:
path, modification time and size); at most max_bottoms/1 of them, then
the cache starts afresh.

Kept without the literal array, which is rebuilt from the list: a
bottom of 1500 literals is some 300 KB held once instead of twice.
*/

:- meta_predicate cached_bottom(+, 2, -).

max_bottoms(150).

%!  cached_bottom(+Example, :Saturate, -Bottom) is det.
%
%   Bottom is Example's bottom clause: from the cache, or made by
%   call(Saturate, Example, Bottom) and kept.
cached_bottom(E, Saturate, Bottom) :-
    (   ground(E),
        bottom_key(E, Key)
    ->  bottom_trie(Trie),
        (   trie_lookup(Trie, Key, b(E1, H, HI, Lits))
        ->  E1 = E,
            LitArray =.. [lits|Lits],
            Bottom = bottom(E, H, HI, Lits, LitArray)
        ;   call(Saturate, E, Bottom),
            Bottom = bottom(E, H, HI, Lits, _),
            trie_insert(Trie, Key, b(E, H, HI, Lits)),
            count_bottom
        )
    ;   call(Saturate, E, Bottom)
    ).

%   Everything the bottom depends on but the background's clauses, which
%   the tag stands for (fails when the problem is not from a file or the
%   target is recursive).
bottom_key(E, k(Tag, I, MaxB, Modes, Dets, Comm, Lazy, E)) :-
    background_tag(Tag),
    \+ ( target(T), determination_(T, T) ),
    setting(i, I),
    setting(maxbottom, MaxB),
    findall(m(K, R, Tm, NA), mode_decl(K, R, Tm, NA), Modes),
    findall(T-B, determination_(T, B), Dets),
    findall(C, commutative_(C), Comm),
    findall(L, lazy_(L), Lazy).

bottom_trie(Trie) :-
    (   nb_current('$aleph_bottoms', bt(Trie0, N)),
        max_bottoms(Max), N < Max
    ->  Trie = Trie0
    ;   (   nb_current('$aleph_bottoms', bt(Old, _))
        ->  trie_destroy(Old)
        ;   free_at_thread_exit         % this thread's first
        ),
        trie_new(Trie),
        nb_setval('$aleph_bottoms', bt(Trie, 0))
    ).

%   As the group cache: a thread other than main frees its bottoms when
%   it ends.
free_at_thread_exit :-
    (   thread_self(main) -> true
    ;   thread_at_exit(catch(free_bottoms, _, true))
    ).

free_bottoms :-
    (   nb_current('$aleph_bottoms', bt(T, _))
    ->  trie_destroy(T),
        nb_setval('$aleph_bottoms', none)
    ;   true
    ).

count_bottom :-
    nb_getval('$aleph_bottoms', BT),
    arg(2, BT, N0), N is N0 + 1,
    nb_setarg(2, BT, N).
