% A problem whose background raises a domain error on one example: the
% engine counts it as failure, as ALEPH does.
:- set(verbose, 0).
:- set(minpos, 2).

:- modeh(1, fine(+thing)).
:- modeb(1, shape(+thing, #shape)).
:- modeb(1, weight(+thing, #weight)).
:- determination(fine/1, shape/2).
:- determination(fine/1, weight/2).

shape(a, round).
shape(b, round).
shape(c, square).
shape(d, round).

% No weight is known for d: a domain error, which proves nothing.
weight(X, heavy) :- memberchk(X, [a, b, c]).
weight(d, _) :- throw(error(domain_error(weighed_thing, d), _)).

thing(X) :- atom(X).
