:- module(plocrl_decision,
          [ write_decision_tables/2,    % +Dir, +Results
            write_decision_tables/3,    % +Dir, +Results, +Options
            experiment_decisions/3,     % +Dir, +Options, -Decisions
            results_decisions/4,        % +Dir, +Results, +Options, -Decisions
            decisions_decided/3,        % +Decisions, +Rule, -Decided
            decision_tables/3,          % +Results, +Decisions, -Tables
            clause_prefix/6,            % +Module, +Clause, +Set, +Limit, -Held, -Bindings
            clause_held/5,              % +Module, +Clause, +Set, +Limit, -Held
            clause_body_length/2,       % +Clause, -Length
            decision_choose/3,          % +Candidates, +Rule, -Choice
            decision_rule/1,            % ?Rule
            decision_default_rule/1,    % -Rule
            decision_flush_cache/0,
            example_sets/2              % +ExampleFile, -RegionSets
          ]).
:- autoload(library(error), [must_be/2, domain_error/2, type_error/2]).
:- autoload(library(lists), [member/2, append/3, append/2, nth1/3, sum_list/2,
                              list_to_set/2]).
:- autoload(library(apply), [maplist/2, maplist/3, maplist/4, foldl/4, include/3,
                             exclude/3]).
:- autoload(library(option), [option/2, option/3]).
:- autoload(library(pairs), [pairs_keys_values/3]).
:- autoload(library(thread), [concurrent_maplist/3]).
:- use_module(library(plocrl), [load_scene_manifest/1]).
:- autoload(library(plocrl/experiment), [experiment_folder_libraries/2]).
:- use_module(library(plocrl/results), [results_load/2, result_file/4]).
:- use_module(library(plocrl/input_file), [must_be_regular_file/1]).
:- use_module(library(plocrl/proof_timer), [with_proof_timer/2, timed_proof/2]).
:- use_module(library(plocrl/metrics),
              [ decision_tables_of/4, write_table/4 ]).

/** <module> One class per test example: a multi-class decision over the binary theories

An experiment learns one binary theory per class and trial. The report's
multi-class accuracy (7.2: the sum of TP over the classes / the positive
test examples, library(plocrl/metrics)) counts each theory on its own: an
example covered by two theories counts as right for its own class and is
not penalised for the other. This module makes the decision a user of
the theories has to make, one class per example, and measures it.

The decision (ours; the report is silent), on one example (a region set)
and the theories of one trial:

  1. A clause *fires* when its body is provable with its head's set bound
     to the example (each proof limited to time_limit(Seconds), 10 by
     default; a proof out of time does not fire).
  2. Its *quality* is its Laplace precision (P + 1) / (P + N + 2) on the
     TRAINING set of its class's job: P and N the training positives and
     negatives it covers, the runner's clause_stats (the engine's own
     cover count, saved with each result); when a result has no
     clause_stats for its theory, the clause is proved on the job's
     training files trial_T/Class/Class.f and Class.n instead. A clause
     without any record (classify's plain theory files) ranks below every
     clause with one.
  3. One or more clauses fire: the class of the firing clause of best
     quality. Ties: the clause that comes first in the trial's theory,
     the classes' theories being concatenated in the standard order of
     the class names (the order of the result files), each in its own
     clause order.
  4. None fires, by Rule:
       - `nearest` (the default): the class of the clause whose longest
         provable prefix of body literals is the largest share of its
         body (Held / Length, `member/2` literals counting as literals);
         ties by quality, then by theory order as in 3. A clause of which
         no literal holds (Held = 0) is not near: with none left the
         class is `unknown`.
       - `unknown`: the class is `unknown`.
     The default is `nearest` because it is a forced choice, as the
     non-relational baseline (an SVM) makes one: the two accuracies are
     then the same kind of number. Both are always computed, and the
     tables show both.

The longest prefix comes from the same search as the firing test (one
depth-first proof of the body, literal by literal, remembering the
deepest literal reached), so it costs nothing more. The result of every
(clause, example) proof is cached in this process, keyed by the trial's
theories, the experiment's scene manifest and the time limit: a test
example's proofs of all the trial's clauses as one entry, the
training-set fallback's clause by clause. So the report, the tables and
the fallback never prove a clause on an example twice;
decision_flush_cache/0 empties the cache.

What is read from an experiment folder Dir (nothing else is needed, so
any past run can be decided again): Dir/scenes.pl (the scene manifest,
registered with load_scene_manifest/1 so the regions of the example
files resolve to their frames), Dir/trial_T/Class.result (theory and
clause_stats) and the test examples Dir/trial_T/Class/test.f, whose
`class(Class, Set)` facts are the test examples of Class (each test
example is positive for exactly one class). A trial counts the classes
that have a result in it.
*/

:- dynamic prefix_cache_/4.            % ClauseKey, SetKey, Held, Length
:- dynamic example_cache_/3.           % TrialKey, SetKey, Helds (one per clause of the trial)

%!  decision_rule(?Rule) is nondet.
%
%   The rules for an example no clause fires on: `nearest` and `unknown`.
decision_rule(nearest).
decision_rule(unknown).

%!  decision_default_rule(-Rule) is det.
%
%   `nearest` (see the module's documentation for why).
decision_default_rule(nearest).

%!  decision_flush_cache is det.
%
%   Forgets every cached clause proof.
decision_flush_cache :-
    retractall(prefix_cache_(_, _, _, _)),
    retractall(example_cache_(_, _, _)).

:- multifile plocrl_cache:flush_hook/0.
plocrl_cache:flush_hook :- decision_flush_cache.

                 /*******************************
                 *         ONE CLAUSE           *
                 *******************************/

%!  clause_body_length(+Clause, -Length) is det.
%
%   The number of body literals of Clause (a conjunction's members; `true`
%   counts none).
clause_body_length(Clause, Length) :-
    clause_parts(Clause, _, _, Body),
    body_literals(Body, Ls),
    length(Ls, Length).

%!  clause_prefix(+Module, +Clause, +Set, +Limit, -Held, -Bindings) is det.
%
%   Proves Clause's body, literals in order, with its head's set bound to
%   Set, in Module (where the feature predicates and member/2 are seen and
%   a recursive theory's clauses are), within Limit seconds. Held is the
%   number of leading body literals of the longest prefix that was proved
%   (the body's length when the clause fires); Bindings is a copy of
%   Clause's head and body (`Head-Body`) with the bindings of that
%   prefix's first proof: of the whole proof when it fires. Held is -1
%   when the head does not match Set: a ground fact of a theory (an
%   uncovered positive the engine added) about another example neither
%   fires nor is near.
%
%   @error domain_error(theory_clause, Clause) for a head that is not a
%   class's.
clause_prefix(M, Clause, Set, Limit, Held, Bindings) :-
    clause_prefix(M, Clause, Set, Limit, keep, Held, Bindings).

%!  clause_held(+Module, +Clause, +Set, +Limit, -Held) is det.
%
%   Held as clause_prefix/6 gives it, without the bindings (a decision
%   needs only Held: no copy of the clause, its region set included, at
%   each deeper prefix).
clause_held(M, Clause, Set, Limit, Held) :-
    clause_prefix(M, Clause, Set, Limit, nokeep, Held, _).

%   Keep: keep (Bindings as clause_prefix/6) or nokeep (none made).
clause_prefix(M, Clause0, Set, Limit, Keep, Held, Bindings) :-
    copy_term(Clause0, Clause),
    clause_parts(Clause, _, Set0, Body),
    body_literals(Body, Ls),
    (   Set0 = Set
    ->  clause_prefix_(Clause0, Clause, Ls, M, Limit, Keep, Held, Bindings)
    ;   Held = -1,                          % a fact of another example
        (   Keep == keep -> copy_term(Clause0, Bindings) ; true )
    ).

clause_prefix_(Clause0, Clause, Ls, M, Limit, Keep, Held, Bindings) :-
    (   Keep == keep -> State = best(-1, none) ; State = best(-1, nokeep) ),
    (   catch(timed_proof(Limit, prefix_proof(Ls, M, 0, State, Clause)),
              time_limit_exceeded, fail)
    ->  length(Ls, Held),
        (   Keep == keep -> Bindings = Clause ; true )
    ;   arg(1, State, Held0),
        Held is max(0, Held0),
        (   Keep == keep
        ->  arg(2, State, Bindings0),
            (   Bindings0 == none -> copy_term(Clause0, Bindings) ; Bindings = Bindings0 )
        ;   true
        )
    ).

% Literal I + 1 is about to be proved: the first I hold. The deepest
% reach and (unless State's second argument is nokeep) a copy of the
% clause's bindings there are kept across backtracking (nb_setarg copies).
prefix_proof(Ls, M, I, State, Clause) :-
    arg(1, State, Best),
    (   I > Best
    ->  nb_setarg(1, State, I),
        (   arg(2, State, nokeep) -> true ; nb_setarg(2, State, Clause) )
    ;   true
    ),
    prefix_proof_(Ls, M, I, State, Clause).

prefix_proof_([], _, _, _, _).
prefix_proof_([L|Ls], M, I, State, Clause) :-
    call(M:L),
    I1 is I + 1,
    prefix_proof(Ls, M, I1, State, Clause).

clause_parts(Clause, Class, Set, Body) :-
    (   Clause = (H :- Body) -> true ; H = Clause, Body = true ),
    (   compound(H), H = class(Class, Set), atom(Class)
    ->  true
    ;   compound(H), compound_name_arguments(H, Class, [Set]), Class \== class
    ->  true
    ;   domain_error(theory_clause, Clause)
    ).

body_literals(B, [B]) :- var(B), !.
body_literals((A, B), Ls) :- !,
    body_literals(A, L1), body_literals(B, L2), append(L1, L2, Ls).
body_literals(true, []) :- !.
body_literals(L, [L]).

                 /*******************************
                 *           CHOOSING           *
                 *******************************/

%!  decision_choose(+Candidates, +Rule, -Choice) is det.
%
%   Candidates is a list cand(Class, Position, Held, Length, Quality), one
%   per clause of the trial's theories: Position its place in the theory
%   order (1, 2, ...), Held and Length as clause_prefix/6 and
%   clause_body_length/2, Quality cover(P, N) (training cover) or
%   `unknown`. Choice is fired(Cand) (the best firing clause), nearest(Cand)
%   (Rule `nearest`, none fired) or `none`. See the module's documentation
%   for the rules.
decision_choose(Cands, Rule, Choice) :-
    must_be(list, Cands),
    (   decision_rule(Rule) -> true ; domain_error(decision_rule, Rule) ),
    include(fired_cand, Cands, Fired),
    (   Fired \== []
    ->  best_by(fired_key, Fired, Best),
        Choice = fired(Best)
    ;   Rule == nearest,
        include(near_cand, Cands, Near),
        Near \== []
    ->  best_by(near_key, Near, Best),
        Choice = nearest(Best)
    ;   Choice = none
    ).

fired_cand(cand(_, _, H, L, _)) :- H =:= L.
near_cand(cand(_, _, H, L, _)) :- H > 0, H < L.

% Smallest key first: better quality, then earlier in the theory.
fired_key(cand(_, Pos, _, _, Q), k(NegL, Pos)) :-
    quality_rank(Q, L), NegL is -L.
near_key(cand(_, Pos, H, Len, Q), k(NegShare, NegL, Pos)) :-
    NegShare is -(H / Len),
    quality_rank(Q, L), NegL is -L.

quality_rank(cover(P, N), L) :- !, L is (P + 1) / (P + N + 2).
quality_rank(_, -1).

best_by(KeyOf, Cands, Best) :-
    maplist([C, K-C]>>call(KeyOf, C, K), Cands, Keyed),
    keysort(Keyed, [_-Best|_]).

                 /*******************************
                 *       AN EXPERIMENT FOLDER   *
                 *******************************/

%!  experiment_decisions(+Dir, +Options, -Decisions) is det.
%
%   results_decisions/4 on the results saved in Dir.
%   @error existence_error(experiment_folder, Dir) without results.
experiment_decisions(Dir, Options, Decisions) :-
    must_be(atom, Dir),
    results_load(Dir, Results),
    (   Results == [] -> throw(error(existence_error(experiment_folder, Dir), _)) ; true ),
    results_decisions(Dir, Results, Options, Decisions).

%!  results_decisions(+Dir, +Results, +Options, -Decisions) is det.
%
%   Decides every test example of every trial of Results (result terms
%   of the experiment folder Dir). Decisions is a list of trial(T,
%   Classes, Examples), Classes the trial's classes (sorted), Examples a
%   list of example(Set, TrueClass, Fired, ByNearest, ByUnknown) in the
%   order of the test files: Fired the classes whose theory fires on Set
%   (sorted), ByRule decided(Class, How) with How fired(Clause) or
%   nearest(Clause, Held, Length) or `none` (Class `unknown`), Clause
%   clause(Class, Index, Quality), Index the clause's place in its class's
%   theory, Quality cover(P, N) or `unknown`.
%
%   Options: time_limit(Seconds) per clause proof (default 10),
%   threads(N) to decide the examples on N threads (default 1).
results_decisions(Dir, Results, Options, Decisions) :-
    must_be(atom, Dir),
    must_be(list, Results),
    must_be(list, Options),
    option(time_limit(Limit), Options, 10),
    must_be(number, Limit),
    (   Limit > 0 -> true ; domain_error(positive_time_limit, Limit) ),
    option(threads(Threads), Options, 1),
    must_be(positive_integer, Threads),
    % The proof modules inherit from user: the libraries of the spec's
    % predicates beyond library(plocrl) go there (a process that did not
    % run the experiment, such as `./plocrl report`, has not loaded them),
    % as the results record them (library(plocrl/theory_description)), or
    % as the folder's spec loads them for results that record none.
    findall(L, ( member(result(_, _, Ps), Results), memberchk(libraries(Ls), Ps),
                 is_list(Ls), member(L, Ls) ), Libs1),
    (   member(result(_, _, Ps), Results), \+ memberchk(libraries(_), Ps)
    ->  experiment_folder_libraries(Dir, Libs0)
    ;   Libs0 = []
    ),
    append(Libs0, Libs1, Libs2),
    list_to_set(Libs2, Libs),
    forall(member(L, Libs), user:use_module(L)),
    directory_file_path(Dir, 'scenes.pl', Manifest),
    (   exists_file(Manifest)
    ->  load_scene_manifest(Manifest),
        read_file_to_string(Manifest, MText, []),
        variant_sha1(MText, Context)
    ;   Context = no_manifest
    ),
    findall(T, member(result(T, _, _), Results), Ts0),
    sort(Ts0, Ts),
    length(Ts, NT),
    (   Threads > 1, NT >= Threads
    ->  %   whole trials on each thread: a trial's own preparation (its
        %   module, clauses and test files) runs in parallel too
        concurrent_maplist(trial_decisions(Dir, Results, Limit, 1, Context), Ts, Decisions)
    ;   maplist(trial_decisions(Dir, Results, Limit, Threads, Context), Ts, Decisions)
    ).

trial_decisions(Dir, Results, Limit, Threads, Context, T, trial(T, Classes, Examples)) :-
    findall(C-Ps, member(result(T, C, Ps), Results), CPs0),
    keysort(CPs0, CPs),
    pairs_keys_values(CPs, Classes, _),
    trial_module(CPs, M),
    maplist(class_clauses(Dir, T, M, Limit, Context), CPs, Clausess),
    append(Clausess, Clauses0),
    foldl([tc(C, I, Cl, Q), tc(C, I, Cl, Q, Pos), Pos, Pos1]>>(Pos1 is Pos + 1),
          Clauses0, Clauses, 1, _),
    trial_test_examples(Dir, T, Classes, SetClasses),
    maplist([tc(_, _, Cl, _, _), Len]>>clause_body_length(Cl, Len), Clauses, Lens),
    variant_sha1(M-Context-Limit, TrialKey),
    Job = decide_example(M, Clauses, Lens, TrialKey, Limit),
    (   Threads > 1
    ->  concurrent_maplist(Job, SetClasses, Examples)
    ;   maplist(Job, SetClasses, Examples)
    ).

%   The example's proofs of the trial's clauses are kept as one cache
%   entry (an entry per clause and example cost a third of a decision),
%   made with one alarm (plocrl/proof_timer), each proof limited to Limit
%   all the same.
decide_example(M, Clauses, Lens, TrialKey, Limit, Set-True,
               example(Set, True, Fired, ByNearest, ByUnknown)) :-
    variant_sha1(Set, SetKey),
    (   example_cache_(TrialKey, SetKey, Helds)
    ->  true
    ;   with_proof_timer(Limit, maplist(clause_held_(M, Limit, Set), Clauses, Helds)),
        assertz(example_cache_(TrialKey, SetKey, Helds))
    ),
    maplist(candidate, Clauses, Lens, Helds, Cands),
    findall(C, ( member(cand(C, _, H, L, _), Cands), H =:= L ), Fired0),
    sort(Fired0, Fired),
    decision_choose(Cands, nearest, CN),
    decision_choose(Cands, unknown, CU),
    choice_decided(CN, Clauses, ByNearest),
    choice_decided(CU, Clauses, ByUnknown).

clause_held_(M, Limit, Set, tc(_, _, Clause, _, _), Held) :-
    clause_held(M, Clause, Set, Limit, Held).

candidate(tc(C, _, _, Q, Pos), Len, Held, cand(C, Pos, Held, Len, Q)).

choice_decided(fired(cand(C, Pos, _, _, _)), Clauses, decided(C, fired(Ref))) :-
    clause_ref(Pos, Clauses, Ref).
choice_decided(nearest(cand(C, Pos, H, L, _)), Clauses, decided(C, nearest(Ref, H, L))) :-
    clause_ref(Pos, Clauses, Ref).
choice_decided(none, _, decided(unknown, none)).

clause_ref(Pos, Clauses, clause(C, I, Q)) :-
    memberchk(tc(C, I, _, Q, Pos), Clauses).

%   One proof per (clause, example, theory, manifest, time limit) in this
%   process;
%   the example is keyed by its hash (a region set of a full frame is
%   long, and there is an entry per clause).
cached_prefix(M, Clause, Set-SetKey, Limit, Context, Held, Len) :-
    variant_sha1(M-Context-Limit-Clause, Key),
    (   prefix_cache_(Key, SetKey, Held0, Len0)
    ->  Held = Held0, Len = Len0
    ;   clause_body_length(Clause, Len),
        clause_held(M, Clause, Set, Limit, Held),
        assertz(prefix_cache_(Key, SetKey, Held, Len))
    ).

%   The trial's theories asserted in one module, named after their
%   content, so a recursive clause proves its own calls and the same
%   theories share one module (and its cache entries) across calls.
trial_module(CPs, M) :-
    findall(Cl, ( member(_-Ps, CPs), memberchk(theory(Th), Ps), member(Cl, Th) ), All),
    variant_sha1(All, Hash),
    atom_concat(plocrl_decision_, Hash, M),
    with_mutex(plocrl_decision_module,
               (   current_module(M), M:current_predicate(plocrl_decision_ready/0)
               ->  true
               ;   M:use_module(library(plocrl)),
                   M:use_module(library(lists), [member/2]),
                   forall(member(Cl, All), ( copy_term(Cl, C), assertz(M:C) )),
                   assertz(M:plocrl_decision_ready)
               )).

%   tc(Class, Index, Clause, Quality) for each clause of the class's
%   theory: quality from clause_stats, else proved on the training files.
class_clauses(Dir, T, M, Limit, Context, C-Ps, TCs) :-
    (   memberchk(theory(Th), Ps), is_list(Th) -> true ; Th = [] ),
    length(Th, NC),
    (   memberchk(clause_stats(St), Ps), length(St, NC)
    ->  maplist([clause(P, N, _), cover(P, N)]>>true, St, Qs)
    ;   Th == []
    ->  Qs = []
    ;   training_sets(Dir, T, C, Pos, Neg),
        maplist(training_cover(M, Limit, Context, Pos, Neg), Th, Qs)
    ),
    findall(tc(C, I, Cl, Q), ( nth1(I, Th, Cl), nth1(I, Qs, Q) ), TCs).

training_sets(Dir, T, C, Pos, Neg) :-
    job_dir(Dir, T, C, JD),
    file_name_extension(C, f, FB), file_name_extension(C, n, NB),
    directory_file_path(JD, FB, FF), directory_file_path(JD, NB, NF),
    example_sets(FF, Pos),
    example_sets(NF, Neg).

training_cover(M, Limit, Context, Pos, Neg, Clause, cover(P, N)) :-
    aggregate_all(count, ( member(S, Pos), fires_cached(M, Clause, S, Limit, Context) ), P),
    aggregate_all(count, ( member(S, Neg), fires_cached(M, Clause, S, Limit, Context) ), N).

fires_cached(M, Clause, S, Limit, Context) :-
    variant_sha1(S, SK),
    cached_prefix(M, Clause, S-SK, Limit, Context, H, L),
    H =:= L.

%   Set-TrueClass of every test example of the trial, from each class's
%   test.f, in file order, each once.
trial_test_examples(Dir, T, Classes, SetClasses) :-
    findall(Set-C,
            ( member(C, Classes),
              job_dir(Dir, T, C, JD),
              directory_file_path(JD, 'test.f', TF),
              example_sets(TF, Sets),
              member(Set, Sets) ),
            All),
    foldl(add_example, All, [], Rev),
    reverse_(Rev, [], SetClasses).

add_example(Set-C, Seen, Seen1) :-
    (   memberchk(Set-C0, Seen)
    ->  (   C0 == C -> Seen1 = Seen
        ;   domain_error(test_example_of_one_class, class([C0, C], Set))
        )
    ;   Seen1 = [Set-C|Seen]
    ).

reverse_([], L, L).
reverse_([X|Xs], L0, L) :- reverse_(Xs, [X|L0], L).

job_dir(Dir, T, C, JD) :-
    result_file(Dir, T, C, RF),
    file_name_extension(JD, result, RF).

%!  example_sets(+File, -Sets) is det.
%
%   The region sets of the examples in an ALEPH example file (X.f, X.n,
%   test.f, test.n as the runner writes them): `class(_, Set)` or a
%   one-argument example `p(Set)`; [] when the file does not exist.
%   @error domain_error(regular_file, File) for a FIFO, device, ...
example_sets(File, Sets) :-
    (   access_file(File, exist)         % a FIFO is an error, not an empty file
    ->  must_be_regular_file(File),
        read_file_to_terms(File, Terms, [encoding(utf8)]),
        findall(S, ( member(E, Terms), example_set(E, S) ), Sets)
    ;   Sets = []
    ).

example_set(class(_, S), S) :- !.
example_set(E, S) :- compound(E), compound_name_arguments(E, _, [S]).

                 /*******************************
                 *            TABLES            *
                 *******************************/

%!  decisions_decided(+Decisions, +Rule, -Decided) is det.
%
%   The decisions of Rule flattened for library(plocrl/metrics): a list of
%   decided(Trial, TrueClass, DecidedClass, NFired), NFired the number of
%   classes whose theory fired.
decisions_decided(Decisions, Rule, Decided) :-
    (   decision_rule(Rule) -> true ; domain_error(decision_rule, Rule) ),
    findall(decided(T, True, D, NF),
            ( member(trial(T, _, Es), Decisions),
              member(example(_, True, Fired, ByN, ByU), Es),
              length(Fired, NF),
              (   Rule == nearest -> ByN = decided(D, _) ; ByU = decided(D, _) ) ),
            Decided).

%!  decision_tables(+Results, +Decisions, -Tables) is det.
%
%   Tables is a list Name-table(Header, Rows) (library(plocrl/metrics)'s
%   decision_tables_of/4 on both rules): decision_multiclass (per trial),
%   decision_summary (mean ± sd over the trials beside the report's
%   measure), decision_classes (per-class precision and recall of both
%   rules beside the binary ones), decision_confusion_nearest and
%   decision_confusion_unknown (true class x decided class, summed over
%   the trials).
decision_tables(Results, Decisions, Tables) :-
    findall(Cs, member(trial(_, Cs, _), Decisions), Css),
    append(Css, Cs0),
    sort(Cs0, Classes),
    decisions_decided(Decisions, nearest, DN),
    decisions_decided(Decisions, unknown, DU),
    decision_tables_of(Results, Classes, [nearest-DN, unknown-DU], Tables).

%!  write_decision_tables(+Dir, +Results) is det.
%!  write_decision_tables(+Dir, +Results, +Options) is det.
%
%   Decides every test example of Results (the result terms of the
%   experiment folder Dir, as write_experiment_tables/3 receives them)
%   and writes the tables of decision_tables/3 as Dir/Name.md and
%   Dir/Name.csv (atomically). Options as results_decisions/4. Results
%   without any result write nothing.
%
%   ==
%   ?- results_load('out/demo/learn', Rs),
%      write_decision_tables('out/demo/learn', Rs).
%   ==
write_decision_tables(Dir, Results) :-
    write_decision_tables(Dir, Results, []).

write_decision_tables(_, [], _) :- !.
write_decision_tables(Dir, Results, Options) :-
    results_decisions(Dir, Results, Options, Decisions),
    decision_tables(Results, Decisions, Tables),
    forall(member(Name-table(H, Rows), Tables),
           ( format(atom(MD), '~w/~w.md', [Dir, Name]),
             format(atom(CSV), '~w/~w.csv', [Dir, Name]),
             write_table(MD, markdown, H, Rows),
             write_table(CSV, csv, H, Rows) )).

%@ ?- experiment_decisions('tests/prolog/fixtures_report/exp', [], [trial(1, Cs, Es)]),
%@    member(example(S, True, Fired, decided(D, _), _), Es), S = [r(Id, _)|_].
%@ Cs = [cereal_box, coffee_mug], Id = cereal_box_1_1_105, True = cereal_box,
%@ Fired = [cereal_box, coffee_mug], D = cereal_box ;
%@ ...
