% Knowledge accumulation, second concept: an object is a flag when two of
% its parts are dots. Written with the parts' colours and shapes it needs
% seven body literals, more than clauselength (6, the head included)
% allows; with the learned dot/1
% (hyp_dot.pl beside this file, the first induce's write_rules) five:
% has(A, B), dot(B), has(A, C), dot(C), different(B, C).
:- set(clauselength, 6).

:- modeh(1, flag(+object)).
:- modeb(*, has(+object, -part)).
:- modeb(1, colour(+part, #colour)).
:- modeb(1, shape(+part, #shape)).
:- modeb(1, dot(+part)).
:- modeb(1, different(+part, +part)).
:- determination(flag/1, has/2).
:- determination(flag/1, colour/2).
:- determination(flag/1, shape/2).
:- determination(flag/1, dot/1).
:- determination(flag/1, different/2).
:- commutative(different/2).

different(X, Y) :- X \== Y.

:- consult(parts).
:- consult(hyp_dot).
