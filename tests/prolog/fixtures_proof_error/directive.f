% An example file with a directive: it runs in the problem's module when
% the file is read, before the examples.
:- assertz(user:seen_directive(yes)).
fine(a).
fine(b).
