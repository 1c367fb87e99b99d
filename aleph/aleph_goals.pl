:- module(aleph_goals,
          [ list_conj/2,            % +Goals, -Conjunction
            conj_list/2             % +Conjunction, -Goals
          ]).

/** <module> Goals as lists and as conjunctions

The engine keeps a clause's body as a list of literals and proves or
prints it as a conjunction; these two convert, for every engine module.
*/

%!  list_conj(+Goals, -Conjunction) is det.
%
%   The right-nested conjunction of Goals; `true` for [].
list_conj([], true).
list_conj([G], G) :- !.
list_conj([G|Gs], (G, C)) :- list_conj(Gs, C).

%!  conj_list(+Conjunction, -Goals) is det.
%
%   The goals of a right-nested conjunction, in order (a goal that is no
%   conjunction is a list of one).
conj_list((A, B), [A|Bs]) :- !, conj_list(B, Bs).
conj_list(A, [A]).
