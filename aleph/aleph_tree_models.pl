:- module(aleph_tree_models,
          [ declare_model/2,        % +Module, +NameArity
            model_leaf/6,           % +Module, +HeadVars, +Vars, +Query, +Examples, -Leaf
            model_prediction/5      % +Module, +Query, +Lit, +Out, -Value
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(lists), [member/2, append/3, nth1/3, numlist/3]).
:- use_module(library(apply), [maplist/3, maplist/4, foldl/4, include/3]).
:- use_module(aleph_settings).
:- use_module(aleph_state, [mode_decl/4]).
:- use_module(aleph_modes, [mode_instance/3]).
:- use_module(aleph_coverage, [bounded_once/1]).
:- use_module(aleph_goals, [list_conj/2]).

/** <module> The models in the leaves of model trees

A model tree (`tree_type` model) has, at each leaf, a model built by one
of the predicates declared with `model(Name/Arity)` in the .b file. Each
such predicate has a body mode with `+` inputs, one `-` output (the
prediction of the dependent value) and one `#` place (the model). As in
ALEPH's lazy evaluation, it is called to build the model with each input
bound to the list of the leaf's examples' values there (its inputs bound
to the leaf's variables, in proof order of the yes tests) and the output
to the list of their dependent values, its `#` place open; it binds the
model. It predicts when called with the inputs of one example and the
model bound, the output open. The model of least mean square error on the
leaf's examples is kept (with `evalfn` accuracy: of most exact
predictions); a leaf where none builds one is a regression leaf (the
mean) or, for a nominal value, the majority class.

A leaf is then leaf(model(Lit, Out), Dist): Lit the model's literal with
its model filled in, sharing the tree's variables, Out its prediction.
*/

%!  declare_model(+Module, +NameArity) is det.
%
%   Kept in the problem module itself, so that it goes with it.
declare_model(M, NA) :-
    (   model_decl_(M, NA) -> true ; assertz(M:'$aleph_model'(NA)) ).

model_decl_(M, NA) :-
    current_predicate(M:'$aleph_model'/1),
    M:'$aleph_model'(NA).

%!  model_leaf(+M, +HeadVars, +Vars, +Query, +Examples, -Leaf) is semidet.
%
%   The best model of the leaf's Examples (Id-Value-InputValues), or
%   fails when no declared model builds one. Leaf is leaf(model(Lit,
%   Out), _), its distribution the grower's to fill in (it has it).
model_leaf(M, HeadVars, Vars, Query, Exs, leaf(model(Lit, Out), _)) :-
    findall(E-(Vars-Lit0-Out0), candidate_model(M, HeadVars, Vars, Query, Exs, Lit0, Out0, E), Found),
    Found \== [],
    keysort(Found, [_-(Vars1-Lit-Out)|_]),
    Vars1 = Vars.           % findall/3 copied the leaf's variables: the tree's again

candidate_model(M, HeadVars, Vars, Query, Exs, Lit, Out, Err) :-
    model_decl_(M, NA),
    mode_decl(body, _, T, NA),
    mode_instance(T, Lit, Places),
    include(place_kind(out), Places, [place(Out, out, _)]),
    include(place_kind(const), Places, [place(Model, const, _)]),
    bind_inputs(Places, Vars, Ins),
    maplist(example_inputs(M, HeadVars, Query, Ins), Exs, Rows),
    \+ memberchk(none, Rows),
    columns(Ins, Rows, Cols),
    maplist(example_value, Exs, Actuals),
    copy_term(Ins-Out-Lit-Model, Cols-Actuals-Fit-FitModel),
    catch(bounded_once(M:Fit), _, fail),
    ground(FitModel),
    Model = FitModel,
    maplist(predict(M, Ins, Out, Lit), Rows, Preds),
    error(Preds, Actuals, Err).

%   Inputs bound to the leaf's variables of their type, in mode order.
bind_inputs([], _, []).
bind_inputs([place(V, in, Ty)|Ps], Vars, [V|Ins]) :- !,
    member(W-Ty, Vars), V = W,
    bind_inputs(Ps, Vars, Ins).
bind_inputs([_|Ps], Vars, Ins) :-
    bind_inputs(Ps, Vars, Ins).

%   The values of the model's inputs on one example: the first solution
%   of the leaf's query there (none when it has none).
example_inputs(M, HeadVars, Query, Ins, _-_-Vals, Row) :-
    copy_term(t(HeadVars, Query, Ins), t(Vals, Q1, Row0)),
    list_conj(Q1, G),
    (   bounded_once(M:G) -> Row = Row0 ; Row = none ).

columns([], _, []) :- !.
columns(Ins, Rows, Cols) :-
    length(Ins, K),
    numlist(1, K, Is),
    maplist(column(Rows), Is, Cols).

predict(M, Ins, Out, Lit, Row, Pred) :-
    copy_term(Ins-Out-Lit, Row-P-G),
    (   catch(bounded_once(M:G), _, fail) -> Pred = P ; Pred = none ).

error(Preds, Actuals, Err) :-
    (   setting(evalfn, accuracy)
    ->  foldl(count_equal, Preds, Actuals, 0, Right),
        length(Actuals, N),
        Err is -(Right / N)
    ;   foldl(square_error, Preds, Actuals, 0.0, SSE),
        length(Actuals, N),
        Err is SSE / N
    ).

square_error(P, A, E0, E) :-
    (   number(P), number(A) -> E is E0 + (P - A) ** 2 ; E = inf ).

%!  model_prediction(+M, +Query, +Lit, +Out, -Value) is semidet.
%
%   The value a model leaf predicts for an example whose head variables
%   Query and Lit already share: Query's first solution, then the model.
model_prediction(M, Query, Lit, Out, Value) :-
    append(Query, [Lit], Gs),
    list_conj(Gs, G),
    catch(bounded_once(M:G), _, fail),
    Value = Out.


% Column I of the rows (named, not a lambda: see aleph_tree's helpers).
column(Rows, I, Col) :- maplist(nth1(I), Rows, Col).

% Named, not lambdas: a lambda is copied at each call (library(yall)
% loaded at run time), and one with outer variables breaks when yall is
% loaded before this file compiles.
place_kind(Kind, place(_, Kind, _)).
example_value(_-V-_, V).
count_equal(P, A, K0, K) :- ( P == A -> K is K0 + 1 ; K = K0 ).
