% As errors.b, the body predicate needing a record of every example; the
% negative example e has none.
:- set(verbose, 0).
:- set(minpos, 2).

:- modeh(1, fine(+thing)).
:- modeb(1, checked(+thing, #shape)).
:- determination(fine/1, checked/2).

checked(X, S) :- record(X), shape(X, S).

shape(a, round).
shape(b, round).
shape(c, square).

record(X) :-
    (   memberchk(X, [a, b, c]) -> true
    ;   throw(error(existence_error(record, X), _))
    ).
