:- module(aleph_modes,
          [ mode_instance/3,        % +Template, -Goal, -Places
            type_ok/3,              % +Module, +Type, +Value
            body_modes/2,           % +Target, -Modes
            head_mode/3,            % +Example, -Recall, -Template
            dependent_place/3       % +NameArity, +ErrorDomain, -Place
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(lists), [member/2, nth1/3]).
:- use_module(library(error), [domain_error/2]).
:- use_module(aleph_state).
:- use_module(aleph_settings, [setting/2]).
:- use_module(aleph_proof_error, [proof_error/1]).

/** <module> Mode declarations

A mode template such as `angle(+region, +region, #angle_bin)` or the
structured `(+plane_set) = [-plane1|-plane_set]` is turned into a goal with
a fresh variable at every `+T`, `-T` and `#T`, and a list of places
`place(Var, Role, Type)`, Role one of `in`, `out`, `const`.
*/

%!  mode_instance(+Template, -Goal, -Places) is det.
mode_instance(T, G, Places) :-
    instance_(T, G, Places, []).

instance_(T, G, [place(G, Role, Type)|Ps], Ps) :-
    compound(T), T =.. [Op, Type], marker(Op, Role), !.
instance_(T, G, Ps0, Ps) :-
    compound(T), !,
    compound_name_arguments(T, N, As),
    instance_list(As, Gs, Ps0, Ps),
    compound_name_arguments(G, N, Gs).
instance_(T, T, Ps, Ps).

instance_list([], [], Ps, Ps).
instance_list([A|As], [G|Gs], Ps0, Ps) :-
    instance_(A, G, Ps0, Ps1),
    instance_list(As, Gs, Ps1, Ps).

marker(+, in).
marker(-, out).
marker(#, const).

%!  type_ok(+Module, +Type, +Value) is semidet.
%
%   Value has Type: true when Module has no Type/1, otherwise the type
%   predicate decides (as with `region(r(s,1))`). A type predicate may be
%   the problem's own or imported (library(plocrl) exports region/1);
%   of the built-ins only the type tests count (a type named `halt` must
%   not halt).
type_ok(M, Type, Value) :-
    atom(Type),
    functor(G, Type, 1),
    (   type_predicate(M, G)
    ->  arg(1, G, Value),
        catch(\+ \+ M:G, Err, proof_error(Err))
    ;   true
    ).

type_predicate(M, G) :-
    functor(G, N, 1),
    current_predicate(M:N/1),
    (   predicate_property(M:G, built_in)
    ->  memberchk(N, [atom, atomic, number, integer, float, callable,
                      compound, ground, string, is_list])
    ;   true
    ).

%!  body_modes(+Target, -Modes) is det.
%
%   The body modes allowed for Target by its determinations, as
%   mode(Recall, Template, Name/Arity) in declaration order.
body_modes(T, Modes) :-
    findall(mode(R, Tm, NA),
            ( mode_decl(body, R, Tm, NA), determination_(T, NA) ),
            Modes).

%!  head_mode(+Example, -Recall, -Template) is semidet.
%
%   The first head mode whose template matches Example.
head_mode(E, R, T) :-
    functor(E, N, A),
    mode_decl(head, R, T, N/A),
    mode_instance(T, G, _),
    \+ G \= E, !.

%!  dependent_place(+NameArity, +ErrorDomain, -Place) is det.
%
%   The place of the dependent value (a tree's class, a regression's
%   value): the `dependent` setting, else the head mode's first `#` or
%   `-` place.
%   @error domain_error(ErrorDomain, NameArity) when there is none.
dependent_place(NA, Domain, Dep) :-
    (   setting(dependent, Dep), integer(Dep) -> true
    ;   mode_decl(head, _, T, NA),
        T =.. [_|As],
        nth1(Dep, As, A), compound(A), A =.. [Op, _], memberchk(Op, [#, -])
    ->  true
    ;   domain_error(Domain, NA)
    ).
