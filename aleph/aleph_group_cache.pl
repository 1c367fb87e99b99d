:- module(aleph_group_cache,
          [ note_background/1,      % +BFile
            with_group_cache/2,     % +Kind, :Goal
            group_cache/1,          % -XC
            group_key/4,            % +Module, +HeadTerms, +Goals, -Key
            example_xids/3,         % +XC, +Type, -XIds
            group_handle/3,         % +XC, +Key, -Handle
            group_results/2,        % +XC, -Results
            head_terms/2,           % +Example, -Terms
            unqualify_all/3,        % +Goals, +Module, -Unqualified
            background_tag/1,       % -Tag
            free_at_thread_exit/1,  % :Free
            free_cache/0
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(lists), [member/2]).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_modes, [mode_instance/3]).
:- use_module(aleph_join, [join_store_new/2, join_store_destroy/1, join_store_size/2]).
:- use_module(aleph_native, [group_results_new/1, group_results_free/1, group_results_add/2,
                             group_results_used/2]).

/** <module> The group cache: what each goal group proves, across problems

The group proofs (aleph_group_proofs) prove a clause as independent
groups of goals; a group's result on an example depends only on the
group, the background and the example's terms at the head's variable
places (class(#c, +S): on S), not on the clause around it, the class or
the other examples. So the results are kept per thread, by the group up
to renaming (its goals with the problem module left out, and the head's
variable terms) and by the example's head terms (mapped to an integer
id, a bit of the result bitsets), across the searches of an induce and
across the problems read after it from the same background file: the
jobs of a learning run (one class against the others, trial after trial)
meet the same region sets and many of the same groups again.

The cache also holds the element join's truth tables (aleph_join), by
the same example ids. It is dropped when the background file (path,
modification time or size) or the proof_inferences or element_join
setting differs from the one it was made for, and when it holds more
than 300000 groups with a result or 200000 join tables. A problem not read
from a file (no note_background/1) gets a fresh cache per induce.
Clauses added to a problem module by hand after read_all are not seen by
the cache's key: read the problem again.
*/

:- meta_predicate with_group_cache(+, 0), free_at_thread_exit(0).

max_groups(300000).
max_tables(200000).     % element join tables (a binary one: 2 x 66 integers at most)

%!  note_background(+BFile) is det.
%
%   Records which background file the problem just read comes from.
note_background(B) :-
    (   catch(( time_file(B, T), size_file(B, S) ), _, fail)
    ->  nb_setval('$aleph_background', bg(B, T, S))
    ;   nb_setval('$aleph_background', none)
    ).

%!  with_group_cache(+Kind, :Goal) is semidet.
%
%   Goal with a group cache: Kind `shared` (an induce: the thread's
%   cache, when the problem came from a file) or `fresh` (a search alone:
%   a fresh cache, unless one is active already).
with_group_cache(Kind, G) :-
    (   nb_current('$aleph_group_cache', Name), Name \== none
    ->  once(G)
    ;   Kind == shared, current_tag(Tag), Tag \== none
    ->  shared_cache(Tag),
        nb_getval('$aleph_xcache', XC),
        nb_setarg(6, XC, xa(none, none, none)),   % example ids of this problem
        setup_call_cleanup(nb_setval('$aleph_group_cache', '$aleph_xcache'),
                           once(G),
                           nb_setval('$aleph_group_cache', none))
    ;   new_xc(none, XC),
        setup_call_cleanup(( nb_setval('$aleph_xcache_tmp', XC),
                             nb_setval('$aleph_group_cache', '$aleph_xcache_tmp') ),
                           once(G),
                           ( nb_getval('$aleph_xcache_tmp', XC1),
                             destroy_xc(XC1),
                             nb_setval('$aleph_xcache_tmp', none),
                             nb_setval('$aleph_group_cache', none) ))
    ).

%!  background_tag(-Tag) is semidet.
%
%   What the caches across problems are kept for: the background file
%   of the current problem (path, modification time, size) and the
%   proof settings; fails when the problem was not read from a file.
background_tag(Tag) :-
    current_tag(Tag),
    Tag \== none.

current_tag(Tag) :-
    (   nb_current('$aleph_background', BG), BG \== none
    ->  setting(proof_inferences, L),
        setting(element_join, J),
        Tag = tag(BG, L, J)
    ;   Tag = none
    ).

%   xc(Tag, Groups, Ids, NextId, Results, XIds, Join): Groups maps a
%   group key to its record's handle in Results (aleph_native: per record
%   what the group is known to prove and not to prove, by example id),
%   Ids an example's head terms to its id; XIds the ids of the current
%   problem's examples by type; Join the element join's tables
%   (aleph_join), by example id.
new_xc(Tag, xc(Tag, G, I, 0, R, xa(none, none, none), J)) :-
    trie_new(G), trie_new(I),
    group_results_new(R),
    join_store_new(R, J).

destroy_xc(xc(_, G, I, _, R, _, J)) :-
    trie_destroy(G), trie_destroy(I),
    group_results_free(R),
    join_store_destroy(J).

shared_cache(Tag) :-
    (   nb_current('$aleph_xcache', XC0), XC0 = xc(Tag0, _, _, _, R, _, J)
    ->  group_results_used(R, Count),
        (   Tag0 == Tag, max_groups(Max), Count =< Max,
            join_store_size(J, NT), max_tables(MaxT), NT =< MaxT
        ->  true
        ;   destroy_xc(XC0),
            new_xc(Tag, XC), nb_setval('$aleph_xcache', XC)
        )
    ;   new_xc(Tag, XC), nb_setval('$aleph_xcache', XC),
        free_at_thread_exit(free_cache)
    ).

%!  free_at_thread_exit(:Free) is det.
%
%   In a thread other than main, Free runs when the thread ends: its
%   caches (tries) are freed then, not at some later atom garbage
%   collection. A learning run's workers end with the run, and the next
%   run's would otherwise hold theirs beside it.
free_at_thread_exit(Free) :-
    (   thread_self(main) -> true
    ;   thread_at_exit(catch(Free, _, true))
    ).

%!  free_cache is det.
%
%   Frees this thread's group cache (every group result and join table).
free_cache :-
    (   nb_current('$aleph_xcache', XC), XC = xc(_, _, _, _, _, _, _)
    ->  destroy_xc(XC),
        nb_setval('$aleph_xcache', none)
    ;   true
    ).

%!  group_cache(-XC) is semidet.
%
%   The active cache (fails when there is none).
group_cache(XC) :-
    nb_current('$aleph_group_cache', Name), Name \== none,
    nb_getval(Name, XC).

%!  group_key(+Module, +HeadTerms, +Goals, -Key) is det.
%
%   The key of a group: the head's terms at its variable places
%   (head_terms/2 of the clause head) and the goals, Module's own goals
%   unqualified (the problem module changes from one problem to the
%   next).
group_key(M, HTs, Gs, HTs-UGs) :-
    unqualify_all(Gs, M, UGs).

%!  unqualify_all(+Goals, +Module, -Unqualified) is det.
%
%   Goals with Module's own goals unqualified (the others as they are).
unqualify_all([], _, []).
unqualify_all([Q|Qs], M, [G|Gs]) :-
    (   Q = M1:G0, M1 == M -> G = G0 ; G = Q ),
    unqualify_all(Qs, M, Gs).

%!  head_terms(+Example, -Terms) is det.
%
%   The terms at the head mode's + and - places (the whole term when
%   there is no head mode), Example's own terms (its variables shared:
%   the element join numbers a clause head's variables by them).
head_terms(E, Ts) :-
    (   target(N/A), mode_decl(head, _, HT, N/A),
        mode_instance(HT, G, Places),
        G = E
    ->  place_terms(Places, Ts)
    ;   Ts = E
    ).

place_terms([], []).
place_terms([place(V, R, _)|Ps], Ts) :-
    (   R == const -> Ts = Ts1 ; Ts = [V|Ts1] ),
    place_terms(Ps, Ts1).

%!  example_xids(+XC, +Type, -XIds) is det.
%
%   The ids of the examples of Type (a term x(Id1, ..., IdN) by example
%   number), made on first use for this problem.
example_xids(XC, Type, XIds) :-
    type_arg(Type, K),
    arg(6, XC, XA),
    arg(K, XA, X0),
    (   X0 \== none
    ->  XIds = X0
    ;   examples_array(Type, Arr),
        Arr =.. [_|Es],
        ids_of(Es, XC, Ids),
        XIds =.. [x|Ids],
        nb_setarg(K, XA, XIds),
        arg(K, XA, XIds1),      % the stored copy, read without copying
        XIds = XIds1
    ).

type_arg(pos, 1).
type_arg(neg, 2).
type_arg(rand, 3).

ids_of([], _, []).
ids_of([E|Es], XC, [Id|Ids]) :-
    head_terms(E, Ts),
    arg(3, XC, IT),
    (   trie_lookup(IT, Ts, Id0)
    ->  Id = Id0
    ;   arg(4, XC, Id),
        trie_insert(IT, Ts, Id),
        Next is Id + 1,
        nb_setarg(4, XC, Next)
    ),
    ids_of(Es, XC, Ids).

%!  group_handle(+XC, +Key, -Handle) is det.
%
%   The handle of the group Key's record in the results of XC (made now,
%   knowing nothing, when the group is new).
group_handle(XC, Key, H) :-
    arg(2, XC, GT),
    (   trie_lookup(GT, Key, H0)
    ->  H = H0
    ;   arg(5, XC, R),
        group_results_add(R, H),
        trie_insert(GT, Key, H)
    ).

%!  group_results(+XC, -Results) is det.
%
%   What the groups of XC are known to prove (aleph_native's
%   group_results_*/N and group_split/10).
group_results(XC, R) :-
    arg(5, XC, R).
