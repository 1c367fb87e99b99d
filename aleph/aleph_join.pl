:- module(aleph_join,
          [ join_plan/5,            % +Module, +Head, +Goals, +Store, -Plan
            plan/5,                 % +Module, +Head, +Goals, +Store, -Plan
            join_proves/5,          % +Plan, +Limit, +Example, +XId, -Result
            join_store_new/2,       % +Results, -Store
            join_store_destroy/1,   % +Store
            join_store_size/2,      % +Store, -Tables
            join_stats/1            % -Stats
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(lists), [member/2, reverse/2]).
:- use_module(library(terms), [mapsubterms/3]).
:- use_module(aleph_settings, [setting/2]).
:- use_module(aleph_native, [group_results_table/4, group_walk_decided/1]).

%!  aleph:join_test_line(+Test, +Var, -Line) is semidet.
%
%   Hook for the background (in module aleph, with the engine's other
%   hooks): call(Line, List, Bits), List a proper list,
%   gives the bits line_bits/4 gives for Test with Var on each element of
%   List (bit I set when Test holds with Var on the I-th element; the
%   error the calls in turn would raise first), by a faster way, such as
%   one foreign call. Test is qualified by the module that defines its
%   predicate; Var and the test's other element variable (bound when the
%   line is made) are its variables. Asked once per test of a plan.
:- multifile aleph:join_test_line/3.

/** <module> The element join: a goal group proved over bitsets of list positions

A group of a clause's body (aleph_refine:sb_components/5) such as

    member(C,S), member(D,S), angle(D,C,'0 ± 15'),
    member(E,S), angle(E,C,'90 ± 15'), angle(E,D,'90 ± 15')

is proved by Prolog by backtracking over the elements of S: on a region
set of 30 regions that fails, up to 30^3 angle/3 calls, and again for the
next group that shares a test. Here such a group is proved as a small
constraint problem over the positions of its lists instead:

- the group "fits" when, with the head bound to a ground example, every
  variable that is not the head's is an element variable: introduced, at
  its first occurrence, by member(V, L) (lists:member/2) with L a head
  variable; and every other literal is a test of at most two distinct
  element variables, the rest head variables and constants (no output
  variable, no recursive target literal);
- per example, each test has a truth table over the element positions,
  made by calling the test on the elements (the calls the Prolog proof
  makes, with the same constants; so the same truth), or by one call
  where the background answers the hook aleph:join_test_line/3 with the
  same bits and the same first error: a unary test one bitset (bit I:
  the test holds of element I), a binary test t(X, Y) a row per
  position of X (the positions J of Y with t(e_I, e_J)) and a column
  per position of Y, each row and column made when first needed.
  t(X, X) is a unary test (the diagonal);
- the variables are chosen in clause order, each from its domain: its
  list's positions AND its unary tables AND, for each binary test with a
  variable chosen before, that variable's row or column; backtracking
  over the set bits, lowest first. As member/2, two variables of one
  list may take the same element.

Tables are kept by the test with its element variables abstracted (and
the head's variables numbered) and by the example's id of the group
cache (aleph_group_cache), so they live and die with the group cache:
across clauses, searches, induces and the problems of one background.

Exactness: the background's tests are pure and deterministic (as ALEPH
assumes), so a group fits-and-joins exactly when the Prolog proof of the
group succeeds. Left to the Prolog proof, which then gives what it gave
before: an example whose list is not a ground proper list, a test call
that raises an error (the Prolog proof counts a raised error as failure
of the whole group), a table line made by calls in turn that needs
more than `proof_inferences` inferences (a test that does not end on
some element: the Prolog proof, bounded, may never call it there), and
a join of three or more variables that needs more than
`proof_inferences` in all (a line of aleph:join_test_line/3 is one
foreign call, about one inference, so such joins are now decided more often where the
Prolog proof would have run out: the first difference below). A join
of one or two variables is otherwise polynomial (a line per
position and test) and is not bounded as a whole. Two differences are
possible: a group the join decides where the Prolog proof would have
run out of inferences (it then fails and counts a limit hit; the join
gives the true answer), and a group the join proves without making the
line on which a test would raise an error that the Prolog proof meets
first (the Prolog proof fails; the join, choosing the smallest domain
first, may never call the test there).
*/

%   Store: js(Tests, Tables, Counts, Ground, Plans, Results): Tests maps an abstracted
%   test to its id, Tables t(TestId, XId) to a table (an integer bitset
%   for a unary test, tab(Rows, Cols) for a binary one, -1 where a row or
%   a column is not made yet); Counts c(NextTestId, Tables); Ground
%   g(Flags), Flags by XId + 1: 1 for a ground example, 2 for one that is
%   not, unbound when not checked yet; Plans the plans made (plan/5), by
%   head and goals with the problem module left out; Results the group
%   results (aleph_native) that hold a copy of each unary table.

%!  join_store_new(+Results, -Store) is det.
%
%   A store whose unary tables are also set in Results, the group cache's
%   results (aleph_native's group_results_table/4).
join_store_new(R, js(T, B, c(0, 0), g(F), P, R)) :-
    trie_new(T), trie_new(B), trie_new(P),
    functor(F, f, 1024).

%!  join_store_destroy(+Store) is det.
join_store_destroy(js(T, B, _, _, P, _)) :-
    trie_destroy(T), trie_destroy(B), trie_destroy(P).

%!  join_store_size(+Store, -Tables) is det.
join_store_size(js(_, _, c(_, N), _, _, _), N).

%!  join_stats(-Stats) is det.
%
%   Stats = join(Proofs, Fallbacks, Tables, Rows): group proofs by the
%   join (those of unary joins that the group cache's walk decided from
%   the tables included), those left to the Prolog proof, and the tables
%   and binary rows and columns made, so far in this thread.
join_stats(join(P, F, T, R)) :-
    stats(S),
    S = s(P0, F, T, R),
    group_walk_decided(W),
    P is P0 + W.

%   The counts in a per-thread global variable (flag/3 takes a mutex:
%   5 % of a job at a count per group proof).
stats(S) :-
    (   nb_current('$aleph_join_stats', S0), S0 \== []
    ->  S = S0
    ;   nb_setval('$aleph_join_stats', s(0, 0, 0, 0)),
        nb_getval('$aleph_join_stats', S)
    ).

count(I) :-
    stats(S),
    arg(I, S, N0), N is N0 + 1,
    nb_setarg(I, S, N).

		 /*******************************
		 *            PLANS             *
		 *******************************/

%!  join_plan(+Module, +Head, +Goals, +Store, -Plan) is semidet.
%
%   Plan: the join of the group Goals (module-qualified, in clause order)
%   of a clause with head Head, in problem Module; fails when the group
%   does not fit. Plan has its own copy of Head and Goals, so it can be
%   kept (nb_setarg/3) apart from them.
join_plan(M, H0, Gs0, Store, Plan) :-
    copy_term(H0-Gs0, H-Gs),
    aleph_group_cache:head_terms(H, HTs),
    term_variables(H, HVs),
    term_variables(HTs, HTVs),
    forall(member(V, HVs), var_in(V, HTVs)),
    plan_goals(Gs, M, HTs, HVs, [], Es, [], Tests0),
    Es \== [],
    reverse(Es, Elems),
    reverse(Tests0, Tests),
    list_binds(Elems, [], Lists),
    var_records(Elems, Elems, Tests, Store, [], SlotsR, Vars),
    reverse(SlotsR, SlotList),
    Slots =.. [slots|SlotList],
    (   Vars = [v(_, _, Us, [], _, _)], Us \== [], Lists = [lb(L, _, _)]
    ->  Plan = unary(H, L, Us)       % one variable, unary tests only
    ;   Plan = plan(H, Lists, Vars, Slots)
    ).

var_in(V, [W|Ws]) :- ( V == W -> true ; var_in(V, Ws) ).

%!  plan(+Module, +Head, +Goals, +Store, -Plan) is semidet.
%
%   As join_plan/5, made once per head and group (up to renaming) in the
%   Store's life: the searches of one problem and the problems of one
%   background (a class's trials) meet the same groups again, and a plan
%   depends on the problem only through its module, which is left out of
%   the plan kept (each problem module holds the same background). A
%   group that does not fit is kept as `none`. At most max_plans/1 are
%   kept, then they start afresh.
plan(M, H, Gs, Store, Plan) :-
    Store = js(_, _, _, _, Plans, _),
    aleph_group_cache:unqualify_all(Gs, M, UGs),
    Key = k(H, UGs),
    (   trie_lookup(Plans, Key, Kept)
    ->  true
    ;   (   join_plan(M, H, Gs, Store, Plan0)
        ->  mapsubterms(module_var(M, MV), Plan0, Plan1),
            Kept = p(MV, Plan1)
        ;   Kept = none
        ),
        keep_plan(Store, Plans, Key, Kept)
    ),
    Kept = p(M, Plan).

keep_plan(Store, Plans, Key, Kept) :-
    (   trie_property(Plans, value_count(N)), max_plans(Max), N >= Max
    ->  trie_destroy(Plans),
        trie_new(Fresh),
        nb_setarg(5, Store, Fresh),
        trie_insert(Fresh, Key, Kept)
    ;   trie_insert(Plans, Key, Kept)
    ).

max_plans(60000).                   % some 320 bytes each

module_var(M, V, A, V) :- A == M.

%   Es: e(Var, ListVar, Arr, All, Pos) per element variable (latest
%   first); Tests: test(Q, ElemVars, Key).
plan_goals([], _, _, _, Es, Es, Ts, Ts).
plan_goals([Q|Qs], M, HTs, HVs, Es0, Es, Ts0, Ts) :-
    Q = M1:G,
    atom(M1), M1 \== aleph_coverage,        % not a recursive literal
    (   G = member(V, L), var(V), var(L),
        \+ var_in(V, HVs), \+ elem_of(V, Es0, _),
        var_in(L, HVs),
        lists_member(M1)
    ->  Es1 = [e(V, L, _Arr, _All, _Pos)|Es0], Ts1 = Ts0
    ;   term_variables(G, Vs),
        test_vars(Vs, HVs, Es0, EVs),
        EVs = [_|Rest], ( Rest = [] ; Rest = [_] ),
        (   M1 == M -> G0 = G ; G0 = Q ),
        test_key(HTs, EVs, Es0, G0, Key),
        Es1 = Es0, Ts1 = [test(Q, EVs, Key)|Ts0]
    ),
    plan_goals(Qs, M, HTs, HVs, Es1, Es, Ts1, Ts).

lists_member(M) :-
    (   M == lists -> true
    ;   predicate_property(M:member(_, _), imported_from(lists))
    ).

elem_of(V, [E|Es], E1) :-
    E = e(W, _, _, _, _),
    (   V == W -> E1 = E ; elem_of(V, Es, E1) ).

%   The element variables of a test (in order of first occurrence); every
%   variable is a head or an element variable.
test_vars([], _, _, []).
test_vars([V|Vs], HVs, Es, EVs) :-
    (   var_in(V, HVs)
    ->  EVs = EVs1
    ;   elem_of(V, Es, _)
    ->  EVs = [V|EVs1]
    ),
    test_vars(Vs, HVs, Es, EVs1).

%   A test's key: the head's terms, the lists of its element variables
%   and its goal, the element variables as '$e'(1) and '$e'(2) and the
%   head's variables numbered: ground, the same for the same test in any
%   clause of any problem with this head.
test_key(HTs, EVs, Es, G, Key) :-
    findall(L, ( member(V, EVs), elem_of(V, Es, e(_, L, _, _, _)) ), Ls),
    copy_term(k(EVs, HTs, Ls, G), k(EVs1, HTs1, Ls1, G1)),
    bind_slots(EVs1, 1),
    Key = k(HTs1, Ls1, G1),
    numbervars(Key, 0, _),
    ground(Key).

bind_slots([], _).
bind_slots(['$e'(I)|Vs], I) :- I1 is I + 1, bind_slots(Vs, I1).

%   The distinct lists: lb(ListVar, Arr, All) (Arr and All shared with
%   the element variables of that list, bound per example).
list_binds([], Ls, Ls).
list_binds([e(_, L, Arr, All, _)|Es], Ls0, Ls) :-
    (   member(lb(L1, Arr1, All1), Ls0), L1 == L
    ->  Arr = Arr1, All = All1, Ls1 = Ls0
    ;   Ls1 = [lb(L, Arr, All)|Ls0]
    ),
    list_binds(Es, Ls1, Ls).

%   v(Arr, All, Unary, Links, Dom, Pos) per element variable in clause
%   order (Dom and Pos bound per example: its base domain, its position):
%   Unary u(TestId, X, Line, L) its unary tests (X of list L), Links its
%   binary tests t(X, Y): l(Slot, Side, PosJ, Fixed, FixedArr, Var,
%   VarList, Line), Line how a line of the test is made (line_maker/3),
%   Side 1 (it is Y: the row of X's position PosJ) or 2 (it
%   is X: the column of Y's position PosJ), used when the other variable
%   is chosen first; Slot indexes the binary tables of the plan,
%   s(TestId, ArrX, ArrY) each.
var_records([], _, _, _, Ss, Ss, []).
var_records([E|Es], Elems, Tests, Store, Ss0, Ss, [v(Arr, All, Us, Ls, _Dom, Pos)|Vs]) :-
    E = e(V, L, Arr, All, Pos),
    unary_tests(Tests, V, L, Store, Us),
    links(Tests, V, Elems, Store, Ss0, Ss1, Ls),
    var_records(Es, Elems, Tests, Store, Ss1, Ss, Vs).

unary_tests([], _, _, _, []).
unary_tests([test(Q, [X], Key)|Ts], V, L, Store, Us) :-
    X == V, !,
    test_id(Store, Key, Id),
    line_maker(Q, X, Line),
    Us = [u(Id, X, Line, L)|Us1],
    unary_tests(Ts, V, L, Store, Us1).
unary_tests([_|Ts], V, L, Store, Us) :-
    unary_tests(Ts, V, L, Store, Us).

%   A binary test is a link of both its variables: it narrows the one
%   chosen second.
links([], _, _, _, Ss, Ss, []).
links([test(Q, [X, Y], Key)|Ts], V, Es, Store, Ss0, Ss, Ls) :-
    ( X == V ; Y == V ), !,
    test_id(Store, Key, Id),
    elem_of(X, Es, e(_, LX, ArrX, _, PX)),
    elem_of(Y, Es, e(_, LY, ArrY, _, PY)),
    slot(Ss0, Id, ArrX, ArrY, Slot, Ss1),
    (   V == Y
    ->  line_maker(Q, Y, Line), Ls = [l(Slot, 1, PX, X, ArrX, Y, LY, Line)|Ls1]
    ;   line_maker(Q, X, Line), Ls = [l(Slot, 2, PY, Y, ArrY, X, LX, Line)|Ls1]
    ),
    links(Ts, V, Es, Store, Ss1, Ss, Ls1).
links([_|Ts], V, Es, Store, Ss0, Ss, Ls) :-
    links(Ts, V, Es, Store, Ss0, Ss, Ls).

%   Ss: the slots made so far, latest first; slot numbers from 1.
slot(Ss, Id, _, _, Slot, Ss) :-
    nth_slot(Ss, Id, Slot), !.
slot(Ss, Id, ArrX, ArrY, Slot, [s(Id, ArrX, ArrY)|Ss]) :-
    length(Ss, N), Slot is N + 1.

nth_slot(Ss, Id, Slot) :-
    length(Ss, N),
    nth_slot_(Ss, Id, N, Slot).
nth_slot_([s(Id0, _, _)|Ss], Id, N, Slot) :-
    (   Id0 == Id -> Slot = N
    ;   N1 is N - 1, nth_slot_(Ss, Id, N1, Slot)
    ).

test_id(js(T, _, C, _, _, _), Key, Id) :-
    (   trie_lookup(T, Key, Id0)
    ->  Id = Id0
    ;   arg(1, C, Id),
        trie_insert(T, Key, Id),
        Id1 is Id + 1, nb_setarg(1, C, Id1)
    ).

		 /*******************************
		 *            PROOFS            *
		 *******************************/

%!  join_proves(+Plan, +Limit, +Example, +XId, -Result) is det.
%
%   Result is true or false (the group's proof on Example, whose id in
%   the group cache is XId), or fallback: the Prolog proof must decide
%   (the list is not a ground proper list, a test raised an error, a
%   table line needed more than `proof_inferences`, or a join of three or
%   more variables ran out of Limit inferences).
join_proves(Plan, L, E, XI, Res) :-
    aleph_group_cache:group_cache(XC),
    arg(7, XC, Store),
    (   ( L == inf ; \+ needs_bound(Plan) )
    ->  catch(( join_goal(Plan, E, XI, Store) -> Res0 = true ; Res0 = false ),
              _, Res0 = fallback)
    ;   catch(( call_with_inference_limit(join_goal(Plan, E, XI, Store), L, R)
              ->  ( R == inference_limit_exceeded -> Res0 = fallback ; Res0 = true )
              ;   Res0 = false ),
              _, Res0 = fallback)
    ),
    (   Res0 == fallback
    ->  count(2)
    ;   count(1)
    ),
    Res = Res0.

%   A join of one or two variables makes at most a line per position and
%   test (each line within the bound: bounded_line_bits/4) and chooses
%   among at most n^2 position pairs: it runs without a bound as a whole
%   (so it decides where the Prolog proof may have run out). Three or
%   more need the bound, as the Prolog proof.
needs_bound(plan(_, _, [_, _, _|_], _)).

join_goal(unary(H, L, Us), E, XI, Store) :-
    ground_example(Store, XI, E),
    unary_only(Us, H, L, E, XI, Store, -1).
join_goal(plan(H, Lists, Vars, Slots), E, XI, Store) :-
    ground_example(Store, XI, E),
    \+ \+ ( H = E,
            bind_lists(Lists),
            functor(Slots, _, NS),
            functor(Tabs, tabs, NS),
            fetch_tabs(1, NS, Slots, Tabs, XI, Store),
            base_domains(Vars, XI, Store, Keyed),
            keysort(Keyed, Sorted),
            (   solve(Sorted, Tabs) -> Ok = true ; Ok = false ),
            store_tabs(1, NS, Slots, Tabs, XI, Store),
            Ok == true
          ).

%   One variable: its unary tables ANDed, those not made yet made (with
%   the head bound to the example) as they are needed.
unary_only([], _, _, _, _, _, D) :-
    D =\= 0.
unary_only([u(Id, X, Line, _)|Us], H, L, E, XI, Store, D0) :-
    Store = js(_, B, _, _, _, _),
    (   trie_lookup(B, t(Id, XI), Bits)
    ->  true
    ;   \+ \+ ( H = E,
                proper_list(L),
                unary_table(Store, Id, XI, X, Line, L, _) ),
        trie_lookup(B, t(Id, XI), Bits)
    ),
    D is D0 /\ Bits,
    D =\= 0,
    unary_only(Us, H, L, E, XI, Store, D).

%   The example's terms at the head's variable places are ground
%   (checked once per example id), else the Prolog proof decides: tests
%   on elements with variables could bind them for the tests after.
ground_example(js(_, _, _, G, _, _), XI, E) :-
    arg(1, G, F0),
    I is XI + 1,
    functor(F0, _, N),
    (   I =< N
    ->  F = F0
    ;   N1 is max(2 * N, I),
        functor(F1, f, N1),
        copy_flags(N, F0, F1),
        nb_setarg(1, G, F1),
        arg(1, G, F)            % the stored copy
    ),
    arg(I, F, V),
    (   var(V)
    ->  aleph_group_cache:head_terms(E, HTs),     % what the id stands for
        ( ground(HTs) -> V1 = 1 ; V1 = 2 ),
        nb_setarg(I, F, V1)
    ;   V1 = V
    ),
    (   V1 == 1 -> true ; throw(aleph_join(not_ground)) ).

copy_flags(I, F0, F1) :-
    (   I =:= 0
    ->  true
    ;   arg(I, F0, V), ( nonvar(V) -> arg(I, F1, V) ; true ),
        I1 is I - 1,
        copy_flags(I1, F0, F1)
    ).

%   A list the join can index, else the Prolog proof decides.
proper_list(L) :-
    (   is_list(L) -> true ; throw(aleph_join(not_a_list)) ).

bind_lists([]).
bind_lists([lb(L, Arr, All)|Ls]) :-
    proper_list(L),
    Arr =.. [e|L],
    functor(Arr, _, N),
    All is (1 << N) - 1,
    bind_lists(Ls).

%   Each variable's domain: its list's positions and its unary tables.
base_domains([], _, _, []).
base_domains([V|Vs], XI, Store, [K-V|Ks]) :-
    V = v(Arr, All, Us, _, D, _),
    unary_and(Us, Arr, XI, Store, All, D),
    K is popcount(D),
    base_domains(Vs, XI, Store, Ks).

unary_and([], _, _, _, D, D).
unary_and([u(Id, X, Line, L)|Us], Arr, XI, Store, D0, D) :-
    unary_table(Store, Id, XI, X, Line, L, Bits),
    D1 is D0 /\ Bits,
    (   D1 =:= 0
    ->  D = 0                   % the rest need not be made
    ;   unary_and(Us, Arr, XI, Store, D1, D)
    ).

unary_table(js(_, B, C, _, _, R), Id, XI, X, Line, L, Bits) :-
    (   trie_lookup(B, t(Id, XI), Bits0)
    ->  Bits = Bits0
    ;   make_line(Line, L, X, Bits),
        trie_insert(B, t(Id, XI), Bits),
        mirror_table(R, Id, XI, Bits),
        new_table(C)
    ).

%   A unary table also in the group results, whose walk decides a unary
%   join from its tables (group_results_unary/3): as 32-bit chunks, lowest
%   first.
mirror_table(R, Id, XI, Bits) :-
    (   Bits >= 0
    ->  chunks(Bits, Cs),
        group_results_table(R, Id, XI, Cs)
    ;   true                    % not a bitset of positions: left to the join here
    ).

chunks(B, Cs) :-
    (   B =< 0xffffffff
    ->  Cs = [B]
    ;   C is B /\ 0xffffffff, B1 is B >> 32,
        Cs = [C|Cs1],
        chunks(B1, Cs1)
    ).

%   One more table in the store's count (the cache's size bound) and in
%   this thread's statistics.
new_table(C) :-
    arg(2, C, K), K1 is K + 1, nb_setarg(2, C, K1),
    count(3).

%   The binary tables of the plan for this example: tab(Rows, Cols,
%   Changed), Rows and Cols with -1 where not made yet.
fetch_tabs(I, N, Slots, Tabs, XI, Store) :-
    (   I > N
    ->  true
    ;   arg(I, Slots, s(Id, ArrX, ArrY)),
        Store = js(_, B, _, _, _, _),
        (   trie_lookup(B, t(Id, XI), tab(Rs, Cs))
        ->  T = tab(Rs, Cs, same)
        ;   functor(ArrX, _, NX), functor(ArrY, _, NY),
            unmade(NX, Rs), unmade(NY, Cs),
            T = tab(Rs, Cs, new)
        ),
        arg(I, Tabs, T),
        I1 is I + 1,
        fetch_tabs(I1, N, Slots, Tabs, XI, Store)
    ).

unmade(N, T) :-
    functor(T, r, N),
    unmade_(N, T).

unmade_(I, T) :-
    (   I =:= 0 -> true ; arg(I, T, -1), I1 is I - 1, unmade_(I1, T) ).

store_tabs(I, N, Slots, Tabs, XI, Store) :-
    (   I > N
    ->  true
    ;   arg(I, Slots, s(Id, _, _)),
        arg(I, Tabs, tab(Rs, Cs, Ch)),
        Store = js(_, B, C, _, _, _),
        (   Ch == same
        ->  true
        ;   Ch == new
        ->  trie_insert(B, t(Id, XI), tab(Rs, Cs)),
            new_table(C)
        ;   trie_update(B, t(Id, XI), tab(Rs, Cs))
        ),
        I1 is I + 1,
        store_tabs(I1, N, Slots, Tabs, XI, Store)
    ).

%   The variables, the smallest domain first (ties in clause order), each
%   on a position of its domain narrowed by the tests with the variables
%   chosen before it. The order changes which table lines are made, not
%   whether a choice exists.
solve([], _).
solve([_-v(_, _, _, Ls, D0, Pos)|Vs], Tabs) :-
    D0 =\= 0,
    links_and(Ls, Tabs, D0, D),
    D =\= 0,
    bit(D, Pos),
    solve(Vs, Tabs).

%   bit(+Bits, -I): I is a set bit of Bits, lowest first.
bit(B, I) :-
    L is lsb(B),
    (   I = L
    ;   B1 is B xor (1 << L),
        B1 =\= 0,
        bit(B1, I)
    ).

links_and([], _, D, D).
links_and([l(Slot, Side, PJ, F, FArr, V, VL, Line)|Ls], Tabs, D0, D) :-
    (   var(PJ)                 % the other variable comes later
    ->  links_and(Ls, Tabs, D0, D)
    ;   arg(Slot, Tabs, T),
        line(Side, T, PJ, F, FArr, V, VL, Line, Bits),
        D1 is D0 /\ Bits,
        (   D1 =:= 0
        ->  D = 0
        ;   links_and(Ls, Tabs, D1, D)
        )
    ).

%   Side 1: the row of X's position PJ (the positions of Y); side 2: the
%   column of Y's position PJ (the positions of X); made when first
%   asked for, with the fixed variable F on its element.
line(Side, T, PJ, F, FArr, V, VL, Line, Bits) :-
    arg(Side, T, Lines),
    J1 is PJ + 1,
    arg(J1, Lines, B0),
    (   B0 >= 0
    ->  Bits = B0
    ;   arg(J1, FArr, EF),
        \+ \+ ( F = EF,
                make_line(Line, VL, V, B),
                nb_setarg(J1, Lines, B) ),
        arg(J1, Lines, Bits),
        changed(T)
    ).

changed(T) :-
    count(4),
    (   arg(3, T, same) -> nb_setarg(3, T, changed) ; true ).

%   How a line of a test is made: by a faster way the background offers
%   through the hook aleph:join_test_line/3 (asked once, when the plan is
%   made), else by calling the test on each element in turn.
line_maker(Q, V, Line) :-
    (   Q = M:G,
        (   predicate_property(Q, imported_from(DM)) -> true ; DM = M ),
        catch(aleph:join_test_line(DM:G, V, Native), _, fail)
    ->  Line = native(Native)
    ;   Line = calls(Q)
    ).

make_line(native(Native), L, _, Bits) :-
    call(Native, L, Bits).
make_line(calls(Q), L, V, Bits) :-
    bounded_line_bits(L, V, Q, Bits).

%   A line within `proof_inferences`: a test that does not end on some
%   element (which the Prolog proof, stopping at its first solution, may
%   never reach) or costs more than a whole proof may leaves the example
%   to the Prolog proof (join_proves/5 catches aleph_join(limit)). One
%   bound per line, not per call: the bound's set-up costs about as much
%   as a feature call.
bounded_line_bits(L, V, Q, Bits) :-
    setting(proof_inferences, Lim),
    (   Lim == inf
    ->  line_bits(L, V, Q, Bits)
    ;   call_with_inference_limit(line_bits(L, V, Q, Bits0), Lim, R),
        (   R == inference_limit_exceeded
        ->  throw(aleph_join(limit))
        ;   Bits = Bits0
        )
    ).

%   Bit I set when Q holds with V on the I-th element of the list (the
%   calls in list order).
line_bits([], _, _, 0).
line_bits([E|Es], V, Q, B) :-
    (   \+ \+ ( V = E, call(Q) ) -> T = 1 ; T = 0 ),
    line_bits(Es, V, Q, B0),
    B is (B0 << 1) \/ T.
