:- module(aleph_native,
          [ search_index_new/3,         % +Head, +Literals, -Index
            search_index_free/1,        % +Index
            search_index_children/6,    % +Index, +Cache, +Lits, +Mask, +Fast, -Children
            search_index_forget_seen/1, % +Index
            cover_cache_new/1,          % -Cache
            cover_cache_free/1,         % +Cache
            cover_cache_find/4,         % +Cache, +Index, +Lits, -Result
            cover_cache_slot/3,         % +Cache, +Slot, -Found
            cover_cache_put/3,          % +Cache, +Slot, +Entry
            cover_cache_entry/3,        % +Cache, +Slot, -Entry
            group_results_new/1,        % -Results
            group_results_free/1,       % +Results
            group_results_add/2,        % +Results, -Handle
            group_results_set/4,        % +Results, +Handle, +XId, +Proves
            group_results_ids/4,        % +Results, +Handle, +Proves, -XIds
            group_results_used/2,       % +Results, -N
            group_results_table/4,      % +Results, +Test, +XId, +Chunks
            group_results_unary/3,      % +Results, +Handle, +Tests
            group_walk_decided/1,       % -N
            group_split/10,             % +Results, +Handles, +New, +Ids, +K, +Max, +N0, +XIds, +Match, -Result
            aleph_native_objects/2      % -Indexes, -Caches
          ]).

/** <module> The engine's foreign library, as loaded

aleph4pl (aleph/cpp/pl_search_index.cpp and pl_group_results.cpp,
on cpp/core's search_index.hpp and group_results.hpp): the search index
of one search (refinements by variable mask, proof-order insertion, the
literal sets seen), the cover cache (clauses up to renaming, to their
entries), and the group cache's results (what each goal group is known
to prove, and the walk of a clause's examples over them). Found on the
`foreign` search path, or else in the build folder of the checkout that
holds this file (`build/lib`, made by `./plocrl build`).
*/

:- prolog_load_context(directory, Dir),
   atom_concat(Dir, '/../build/lib', Lib),
   (   exists_directory(Lib)
   ->  absolute_file_name(Lib, Abs),
       (   user:file_search_path(foreign, Abs) -> true
       ;   assertz(user:file_search_path(foreign, Abs))   % after any the user gave
       )
   ;   true
   ).

:- use_foreign_library(foreign(aleph4pl)).
