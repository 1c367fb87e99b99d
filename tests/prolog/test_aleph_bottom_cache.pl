/*  The bottom cache (aleph_bottom_cache): a bottom clause kept across
    the problems read from the same background file must be the one
    saturation makes, and must not outlive what it depends on: a mode
    added after read_all, the `i` setting, another background; a
    recursive target's bottoms (proved from the positives) are not kept.

    swipl -p library=aleph -p library=prolog -g "load_test_files([])" \
          -g run_tests -t halt tests/prolog/test_aleph_bottom_cache.pl
*/
:- module(test_aleph_bottom_cache, []).
:- use_module(library(plunit)).
:- use_module(library(aleph)).
:- use_module(aleph_fixtures, [read_fixture/1, fixture_stem/2]).
:- use_module(library(aleph_state), [example/3]).
:- use_module(library(aleph_bottom), [saturate/2, bottom_size/2]).
:- use_module(library(filesex), [directory_file_path/3]).

cached_count(N) :-
    (   nb_current('$aleph_bottoms', T), T \== none
    ->  trie_property(T, value_count(N))
    ;   N = 0
    ).

forget_bottoms :-
    nb_setval('$aleph_bottoms', none).

% The bottom saturation makes now, bypassing the cache.
fresh_bottom(E, B) :-
    aleph_bottom:make_bottom(E, B).

:- begin_tests(aleph_bottom_cache, [setup(forget_bottoms), cleanup(forget_bottoms)]).

test(kept_across_problems_as_made) :-
    read_fixture(trains),
    once(example(pos, 1, E)),
    saturate(E, B0),
    cached_count(N0),
    assertion(N0 =:= 1),
    read_fixture(trains),               % a new problem, the same file
    saturate(E, B1),
    cached_count(N1),
    assertion(N1 =:= 1),                % served from the cache
    fresh_bottom(E, B2),
    assertion(B1 =@= B2),
    assertion(B0 =@= B1),
    B1 = bottom(_, _, _, Lits, Array),
    Array =.. [lits|ALits],
    assertion(ALits == Lits).

test(a_mode_added_after_read_all_is_seen) :-
    read_fixture(trains),
    once(example(pos, 1, E)),
    saturate(E, B0),
    bottom_size(B0, S0),
    % car/8, background the .b file leaves without a mode: its literals join
    with_output_to(string(_),
                   ( modeb(*, car(+train, +car, #len, #roof, #shape, #int, #shape, #int)),
                     determination(eastbound/1, car/8) )),
    saturate(E, B1),
    fresh_bottom(E, B2),
    assertion(B1 =@= B2),
    bottom_size(B1, S1),
    assertion(S1 > S0).

test(the_i_setting_is_part_of_the_key) :-
    read_fixture(trains),
    once(example(pos, 1, E)),
    set(i, 1), saturate(E, B1), fresh_bottom(E, F1),
    set(i, 2), saturate(E, B2), fresh_bottom(E, F2),
    assertion(B1 =@= F1),
    assertion(B2 =@= F2),
    assertion(\+ B1 =@= B2).

test(another_background_another_bottom) :-
    read_fixture(animals),
    once(example(pos, 1, EA)),
    saturate(EA, BA),
    read_fixture(trains),
    once(example(pos, 1, ET)),
    saturate(ET, BT),
    fresh_bottom(ET, FT),
    assertion(BT =@= FT),
    assertion(\+ BA =@= BT).

test(recursive_target_not_kept) :-
    read_fixture(member),
    cached_count(N0),
    once(example(pos, 1, E)),
    saturate(E, B),
    fresh_bottom(E, F),
    cached_count(N1),
    assertion(N1 =:= N0),
    assertion(B =@= F).

% Learning twice in one thread (the second from cached bottoms) gives
% the same theory and clause count.
test(same_theory_from_cached_bottoms) :-
    fixture_stem(trains, Stem),
    Learn = ( with_output_to(string(_),
                             ( read_all(Stem), aleph_induce([verbose=0], T) )),
              aleph_state:clauses_constructed(N) ),
    copy_term(Learn-T-N, L0-T0-N0), call(L0),
    cached_count(C0),
    copy_term(Learn-T-N, L1-T1-N1), call(L1),
    cached_count(C1),
    assertion(C0 > 0),
    assertion(C1 =:= C0),
    assertion(N0 == N1),
    assertion(T0 =@= T1).

% A worker thread's bottoms and group cache are freed when it ends (the
% runner's workers end with each run), not left to atom garbage
% collection.
test(freed_when_the_thread_ends) :-
    fixture_stem(trains, Stem),
    thread_self(Main),
    thread_create(( with_output_to(string(_),
                                   ( read_all(Stem), aleph_induce([verbose=0], _) )),
                    nb_getval('$aleph_bottoms', BT),
                    nb_getval('$aleph_xcache', XC), arg(2, XC, GT),
                    thread_self(Me), thread_send_message(Main, tries(Me, BT, GT)),
                    thread_get_message(go) ),
                  Id, []),
    thread_get_message(tries(Id, B, G)),
    assertion(\+ freed(B)),            % in use while the thread lives
    assertion(\+ freed(G)),
    thread_send_message(Id, go),
    thread_join(Id, Status),
    assertion(Status == true),
    assertion(freed(B)),
    assertion(freed(G)).

freed(Trie) :-
    catch(( trie_gen(Trie, _), fail ; true ), E, true),
    nonvar(E), E = error(existence_error(_, _), _).

% The engine's public flush empties the bottom and group caches; the
% next induce learns the same theory from nothing.
test(public_flush_empties_the_caches) :-
    read_fixture(trains),
    with_output_to(string(_), induce(T0)),
    cached_count(N0),
    assertion(N0 > 0),
    assertion(( nb_current('$aleph_xcache', XC0), XC0 \== none )),
    aleph_flush_caches,
    cached_count(N1),
    assertion(N1 =:= 0),
    assertion(( nb_current('$aleph_xcache', XC1) -> XC1 == none ; true )),
    read_fixture(trains),
    with_output_to(string(_), induce(T1)),
    assertion(T0 =@= T1).

:- end_tests(aleph_bottom_cache).
