:- module(aleph_proof_error,
          [ proof_error/1               % +Error
          ]).

/** <module> Errors raised inside a bounded proof

As in ALEPH, an error a background predicate raises while a clause is
proved on an example (coverage, saturation, lazy evaluation, tree tests)
counts as failure: a feature that cannot be computed on some region
proves nothing there. That is wrong for an error that says the problem
itself is incomplete, such as an example naming data nobody registered:
counting it as failure makes every proof fail and the search learns
ground facts. The background declares such errors with the hook
aleph:propagate_error/1; the engine then lets them through to the caller
of induce/0, sat/1 and the like.
*/

:- multifile aleph:propagate_error/1.

%!  aleph:propagate_error(+Error) is semidet.
%
%   Hook, multifile. True if Error, raised by a background goal inside
%   a bounded proof, must stop the run instead of counting as failure.
%   No clause by default, so every error counts as failure as in ALEPH.
%   library(plocrl) declares `error(existence_error(scene, _), _)`.

%!  proof_error(+Error) is failure.
%
%   The recovery of `catch(Goal, Error, proof_error(Error))` around a
%   background proof: rethrows Error if aleph:propagate_error/1 says so,
%   else fails.
%
%   @error Error itself when the hook declares it.
proof_error(Error) :-
    (   catch(aleph:propagate_error(Error), _, fail)
    ->  throw(Error)
    ;   fail
    ).

%@ ?- catch(proof_error(error(domain_error(bin, x), _)), E, true).
%@ false.
%@ ?- use_module(library(plocrl)),
%@    catch(proof_error(error(existence_error(scene, s), _)), E, true).
%@ E = error(existence_error(scene, s), _).
