:- module(plocrl_native, []).
:- use_foreign_library(foreign(plocrl4pl)).

/** <module> The plocrl foreign library, loaded once

Loads plocrl4pl (cpp/foreign), and defines nothing itself. The foreign
predicates follow one pattern:

  - Each foreign file cpp/foreign/pl_X.cpp registers its predicates in
    its own module, plocrl_X_native (`#define PROLOG_MODULE` at the top
    of the file), so they land there whichever module loads the library
    first.
  - prolog/plocrl/X_native.pl is that module: it exports exactly the
    predicates of pl_X.cpp, documents them, and loads this module
    (`use_module(native, [])`), so loading it is enough to call them.
  - Every library that calls a native predicate imports it from its
    X_native module with an explicit import list and calls it
    unqualified; library(plocrl) re-exports the documented predicates,
    not the natives.

A native predicate checks the types of its arguments and raises ISO
errors carrying the offending value (cpp/foreign/errors_pl.hpp maps the
core's exceptions); the documented libraries check the rest.
*/
