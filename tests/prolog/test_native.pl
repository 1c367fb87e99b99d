:- module(test_native, [test_native/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- use_module(library(plocrl)).
:- use_module(front_end, [checkout_root/1]).

/** <module> The foreign predicates' wiring (library(plocrl/native))

Each foreign file cpp/foreign/pl_X.cpp registers its predicates in module
plocrl_X_native, which prolog/plocrl/X_native.pl exports: exactly the
predicates the file registers, each foreign there. The loader
library(plocrl/native) defines nothing; no Prolog source calls a native
module-qualified; library(plocrl) exports its parts' predicates but
their internals.
*/

test_native :-
    run_tests([native]).

% foreign_file(-X, -File): cpp/foreign/pl_X.cpp, every one.
foreign_file(X, File) :-
    checkout_root(Root),
    directory_file_path(Root, 'cpp/foreign', Dir),
    directory_files(Dir, Names),
    member(Name, Names),
    atom_concat(pl_, Rest, Name),
    atom_concat(X, '.cpp', Rest),
    directory_file_path(Dir, Name, File).

% registrations(+File, -Module, -Indicators): the PROLOG_MODULE of File and
% the Name/Arity of each PREDICATE(Name, Arity) and PREDICATE0(Name) in it.
registrations(File, Module, Indicators) :-
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", "", Lines),
    (   member(Define, Lines),
        string_concat("#define PROLOG_MODULE \"", M1, Define)
    ->  string_concat(M, "\"", M1), atom_string(Module, M)
    ;   Module = none
    ),
    findall(I, ( member(L, Lines), registered(L, I) ), Is),
    msort(Is, Indicators).

registered(Line, Name/Arity) :-
    string_concat("PREDICATE(", Rest, Line), !,
    split_string(Rest, ",)", " ", [N, A|_]),
    atom_string(Name, N), number_string(Arity, A).
registered(Line, Name/0) :-
    string_concat("PREDICATE0(", Rest, Line),
    split_string(Rest, ")", " ", [N|_]),
    atom_string(Name, N).

% A Prolog source line that calls a native module-qualified: a token
% plocrl_..._native: outside a comment line.
qualified_native(Line) :-
    split_string(Line, "", " \t", [Trimmed]),
    \+ string_concat("%", _, Trimmed),
    split_string(Trimmed, " \t(,[{;=\\+", "", Tokens),
    member(T, Tokens),
    string_concat("plocrl_", _, T),
    sub_string(T, _, _, _, "native:").

prolog_source(File) :-
    checkout_root(Root),
    member(Top, [prolog, aleph, experiments, bench]),
    directory_file_path(Root, Top, Dir),
    directory_member(Dir, File, [extensions([pl]), recursive(true)]).

:- begin_tests(native).

test(every_foreign_file_has_its_module, [nondet]) :-
    findall(X, foreign_file(X, _), Xs),
    length(Xs, Count), assertion(Count >= 10),   % the glob sees the files
    forall(foreign_file(X, File),
           ( registrations(File, Module, Indicators),
             atomic_list_concat([plocrl_, X, '_native'], Expected),
             assertion(Module == Expected),
             atomic_list_concat([X, '_native'], Base),
             use_module(library(plocrl/Base), []),
             module_property(Module, exports(Exports0)),
             msort(Exports0, Exports),
             assertion(Indicators \== []),
             assertion(Exports == Indicators),
             forall(member(N/A, Indicators),
                    ( functor(H, N, A),
                      assertion(predicate_property(Module:H, foreign)) )) )).

test(the_loader_defines_nothing, [true(Own == [])]) :-
    use_module(library(plocrl/native), []),
    findall(N/A, ( current_predicate(plocrl_native:N/A),
                   functor(H, N, A),
                   \+ predicate_property(plocrl_native:H, imported_from(_)) ),
            Own).

test(no_qualified_native_calls, [true(Hits == [])]) :-
    findall(File:Line,
            ( prolog_source(File),
              \+ sub_atom(File, _, _, 0, '_native.pl'),
              read_file_to_string(File, Text, []),
              split_string(Text, "\n", "", Lines),
              member(Line, Lines),
              qualified_native(Line) ),
            Hits).

test(qualified_call_is_seen) :-
    once(qualified_native("    plocrl_size_native:size_set_native(d1, S, V).")),
    \+ qualified_native("% plocrl_native:angle_bin_names_native(Bs)"),
    \+ qualified_native("    size_set_native(d1, S, V).").

% library(plocrl)'s header lists its parts' exports (autoload/2 reads it):
% all of them but the internals below, and no native.
test(plocrl_exports_its_parts, [true(Missing-Extra == []-[])]) :-
    Internal = [region_ref/3, table_feature/2, warm_region_set/2],
    findall(PI, ( member(Part, [plocrl_scenes, plocrl_features, plocrl_export, plocrl_cache]),
                  module_property(Part, exports(Es)),
                  member(PI, Es),
                  \+ memberchk(PI, Internal) ),
            Parts0),
    sort(Parts0, Parts),
    module_property(plocrl, exports(Ours0)),
    sort(Ours0, Ours),
    subtract(Parts, Ours, Missing),
    subtract(Ours, Parts, Extra).

:- end_tests(native).
