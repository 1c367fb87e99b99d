% plocrl spec, report section 7.3: the recursive description of stairs in
% the class(Class, RegionSet) form that the experiment runner writes (the
% report's own stairs(RegionSet) form is specs/stairs_recursive.b). The
% modes and determinations are the report's, with its target stairs/1 read
% as class(stairs, _): the recursive literal is class(C, Tail) with the
% head's class constant, so the report's Rule 2 reads
%   class(stairs, B) :- B = [C|D], class(stairs, D).
:- use_module(library(plocrl)).
:- use_module(library(lists), [member/2]).

% As specs/stairs_recursive.b: clauselength 6 and i 3 are the least that
% can find the report's Rule 1 (six literals, three list cells deep).
:- set(clauselength, 6).
:- set(i, 3).
:- set(nodes, 10000).
:- set(minpos, 1).

:- mode(*, class(#class_name, +plane_set)).
:- mode(*, member(-plane1, +plane_set)).
:- mode(*, member(-plane2, +plane_set)).
:- mode(1, angle(+plane1, +plane2, #angle_bin)).
:- mode(1, ((+plane_set) = ([-plane1|-plane_set]))).
:- mode(1, ((+plane_set) = ([-plane2|-plane_set]))).
:- commutative(angle/3).

:- determination(class/2, class/2).
:- determination(class/2, '='/2).
:- determination(class/2, member/2).
:- determination(class/2, angle/3).

class_name(C) :- atom(C).
