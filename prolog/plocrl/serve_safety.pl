:- module(plocrl_serve_safety,
          [ serve_configure/1,          % +Config
            serve_config/2,             % ?Key, -Value
            serve_roots/2,              % ?Kind, -Roots
            serve_root/3,               % ?Name, -Kind, -Dir
            safe_path/3,                % +RootName, +Relative, -Path
            serve_inside/2,             % +RootName, +Path
            guarded/3,                  % +Access, :Handler, +Request
            serve_fail/2,               % +Status, +Message
            read_upload/3,              % +Request, +File, -Bytes
            serve_message/2             % +Error, -Text
          ]).
:- autoload(library(error), [must_be/2]).
:- autoload(library(lists), [member/2]).
:- autoload(library(apply), [exclude/3]).
:- use_module(library(http/html_write), [reply_html_page/2]).
:- use_module(library(http/http_json), [reply_json_dict/2]).

:- meta_predicate guarded(+, 1, +).

/** <module> The workbench's safety: what it serves, who may write, how it fails

The rules every route of library(plocrl/serve) goes through:

  - Files: a request names a file by a root (the name of a `--data`
    folder, or `out`) and a path relative to it. safe_path/3 refuses an
    absolute path, a `..` component and a path that leaves the root by a
    symbolic link anywhere along it (both sides compared with every link
    resolved), with 403; a path that does not exist gets 404.
  - Hosts: every request must name the server's own host and port in its
    Host header (127.0.0.1, localhost or the configured host), so a page
    of another site that gets its name resolved to this machine (DNS
    rebinding) reads nothing; 403 otherwise.
  - Writes: a route that writes takes POST only, and only from a page of
    the server's own origin: the Origin header, or without one the
    Referer, must be the server's `http://Host:Port`; 403 otherwise. A
    page of another origin can still send a request, but it is refused
    before anything is read or written (CSRF).
  - Uploads: read_upload/3 takes at most the configured number of bytes
    (413 above it, and for a body without Content-Length), into a file of
    the server's own.
  - Failures: any error of a handler becomes an error page (or, under
    /api/, a JSON object `{"error": Text}`) with its status, and the
    server goes on.

The configuration is global to the process: one workbench a process.
*/

:- dynamic config_/2.

%!  serve_configure(+Config) is det.
%
%   Config is a list of Key(Value): data(Roots) (Name-Dir pairs), out(Dir),
%   labels(Dir), cache(Dir), upload_limit(Bytes), host(Host), port(Port).
%   Replaces the previous configuration.

serve_configure(Config) :-
    must_be(list, Config),
    retractall(config_(_, _)),
    forall(member(C, Config),
           ( C =.. [K, V], assertz(config_(K, V)) )).

%!  serve_config(?Key, -Value) is semidet.

serve_config(K, V) :-
    config_(K, V0), !,
    V = V0.

%!  serve_roots(?Kind, -Roots) is det.
%
%   Roots are the Name-Dir pairs of Kind `data` or `out`.

serve_roots(data, Roots) :- !,
    (   serve_config(data, Roots) -> true ; Roots = [] ).
serve_roots(out, [out-Dir]) :-
    serve_config(out, Dir), !.
serve_roots(out, []).

%!  serve_root(?Name, -Kind, -Dir) is nondet.

serve_root(Name, Kind, Dir) :-
    member(Kind, [data, out]),
    serve_roots(Kind, Roots),
    member(Name-Dir, Roots).

%!  safe_path(+RootName, +Relative, -Path) is det.
%
%   Path is the absolute path of Relative under the root RootName.
%   Throws serve_error(403, _) for an unknown root, an absolute Relative,
%   a `..` component, or a path whose real location (symbolic links
%   resolved) is outside the root's; serve_error(404, _) for a path that
%   does not exist.

safe_path(RootName, Rel0, Path) :-
    (   atom(RootName), serve_root(RootName, _, Root)
    ->  true
    ;   fail_(403, "no such root: ~w", [RootName])
    ),
    atom_string(Rel0, Rel1),
    (   Rel1 == "" -> Rel = "." ; Rel = Rel1 ),
    (   ( sub_string(Rel, 0, 1, _, "/") ; sub_string(Rel, 0, 1, _, "~") ; sub_string(Rel, _, _, _, "\\") )
    ->  fail_(403, "not a relative path: ~w", [Rel])
    ;   true
    ),
    split_string(Rel, "/", "", Parts),
    (   memberchk("..", Parts)
    ->  fail_(403, "a path may not go up (..): ~w", [Rel])
    ;   true
    ),
    exclude([P]>>memberchk(P, ["", "."]), Parts, Kept),
    atomic_list_concat([Root|Kept], '/', Path0),
    (   exists_file(Path0) -> true
    ;   exists_directory(Path0) -> true
    ;   fail_(404, "no such file: ~w", [Rel])
    ),
    real_path(Root, RealRoot),
    real_path(Path0, Real),
    (   within(Real, RealRoot)
    ->  Path = Path0
    ;   fail_(403, "outside the served folders: ~w", [Rel])
    ).

within(Path, Root) :-
    (   Path == Root
    ->  true
    ;   atom_concat(Root, '/', Prefix),
        sub_atom(Path, 0, _, _, Prefix)
    ).

%!  serve_inside(+RootName, +Path) is semidet.
%
%   True when Path, symbolic links resolved, is under the root RootName:
%   a folder listing shows only what safe_path/3 would serve.

serve_inside(RootName, Path) :-
    serve_root(RootName, _, Root),
    real_path(Root, RealRoot),
    real_path(Path, Real),
    within(Real, RealRoot).

% The path with every symbolic link along it resolved, component by
% component (read_link/3 resolves the last one fully).
real_path(Path, Real) :-
    atomic_list_concat(Parts, '/', Path),
    foldl_real(Parts, '', Real).

foldl_real([], R, R).
foldl_real([P|Ps], Acc, R) :-
    (   P == '' -> Next = Acc
    ;   P == '.' -> Next = Acc
    ;   atomic_list_concat([Acc, P], '/', Cand),
        (   read_link(Cand, _, Target)
        ->  absolute_file_name(Target, T0),
            (   T0 == Cand -> Next = Cand ; real_path(T0, Next) )
        ;   Next = Cand
        )
    ),
    foldl_real(Ps, Next, R).

fail_(Status, Format, Args) :-
    format(string(M), Format, Args),
    serve_fail(Status, M).

%!  serve_fail(+Status, +Message) is det.
%
%   Ends the request with an error page of HTTP Status and Message: it
%   throws serve_error(Status, Message), which guarded/3 answers.

serve_fail(Status, Message) :-
    throw(serve_error(Status, Message)).

                 /*******************************
                 *            GUARD             *
                 *******************************/

%!  guarded(+Access, :Handler, +Request) is det.
%
%   Runs call(Handler, Request) after the host check (and for Access
%   `write` the POST and same-origin checks), turning any error into an
%   error reply.

guarded(Access, Handler, Request) :-
    catch(( check_host(Request),
            check_access(Access, Request),
            (   call(Handler, Request)
            ->  true
            ;   serve_fail(500, "internal error: the request's handler failed")
            ) ),
          E,
          error_reply(E, Request)).

allowed_hosts(Hosts) :-
    (   serve_config(host, H) -> true ; H = '127.0.0.1' ),
    sort(['127.0.0.1', localhost, H], Hosts).

check_host(Request) :-
    serve_config(port, Port),
    (   memberchk(host(Host), Request),
        allowed_hosts(Hosts),
        memberchk(Host, Hosts),
        ( memberchk(port(P), Request) -> P =:= Port ; true )
    ->  true
    ;   serve_fail(403, "this server answers only to its own host name and port")
    ).

check_access(read, _).
check_access(write, Request) :-
    (   memberchk(method(post), Request)
    ->  true
    ;   serve_fail(405, "this route writes: POST only")
    ),
    (   (   memberchk(origin(Origin), Request)
        ->  true
        ;   memberchk(referer(Origin0), Request)
        ->  Origin = Origin0
        ;   serve_fail(403, "a write needs an Origin or Referer header of this server's own pages")
        ),
        own_origin(Origin)
    ->  true
    ;   serve_fail(403, "cross-origin write refused")
    ).

% The Origin, or the Referer's origin part: http://Host:Port, exactly.
own_origin(Origin) :-
    serve_config(port, Port),
    allowed_hosts(Hosts),
    member(H, Hosts),
    format(atom(Own), 'http://~w:~w', [H, Port]),
    (   Origin == Own
    ->  true
    ;   atom_concat(Own, '/', Prefix),
        sub_atom(Origin, 0, _, _, Prefix)
    ), !.

% http_reply(Reply) is how the HTTP library ends a request on purpose
% (http_reply_file/3 sends a file so): it goes on up, as it is.
error_reply(E, _) :-
    compound(E), compound_name_arguments(E, http_reply, [Reply|_]),
    Reply \= not_found(_), !,
    throw(E).
error_reply(E, Request) :-
    error_status(E, Status, Text),
    (   Status >= 500, E \= serve_error(_, _)
    ->  print_message(error, E)
    ;   true
    ),
    memberchk(path(Path), Request),
    (   sub_atom(Path, 0, _, _, '/api/')
    ->  reply_json_dict(_{error: Text, status: Status}, [status(Status)])
    ;   format("Status: ~d~n", [Status]),
        status_title(Status, Title),
        reply_html_page([title(['plocrl: ', Title])],
                        [ h1(Title), p(class(error), Text),
                          p(a(href('/'), 'plocrl workbench')) ])
    ).

error_status(serve_error(S, M), S, M) :- !,
    (   S >= 500 -> print_message(error, format("plocrl serve: ~w", [M])) ; true ).
error_status(http_reply(not_found(P)), 404, T) :- !,
    format(string(T), "no such page: ~w", [P]).
error_status(error(existence_error(http_parameter, P), _), 400, T) :- !,
    format(string(T), "missing parameter: ~w", [P]).
error_status(error(type_error(_, _), context(_, http_parameter(P))), 400, T) :- !,
    format(string(T), "bad value for parameter ~w", [P]).
error_status(error(existence_error(file, F), _), 404, T) :- !,
    format(string(T), "no such file: ~w", [F]).
error_status(error(syntax_error(json(_)), _), 400, "the body is not valid JSON") :- !.
error_status(error(domain_error(scene_file, F), _), 400, T) :- !,
    format(string(T), "not a depth frame that can be read: ~w", [F]).
error_status(E, 400, T) :-
    E = error(Formal, _),
    bad_input(Formal), !,
    serve_message(E, T).
error_status(E, 500, T) :-
    format(string(T), "internal error: ~q", [E]).

% What a request's bad values raise; anything else is the server's fault.
bad_input(domain_error(_, _)).
bad_input(type_error(_, _)).
bad_input(syntax_error(_)).
bad_input(existence_error(K, _)) :- K \== procedure.

status_title(400, 'Bad request') :- !.
status_title(403, 'Forbidden') :- !.
status_title(404, 'Not found') :- !.
status_title(405, 'Method not allowed') :- !.
status_title(413, 'Too large') :- !.
status_title(_, 'Error').

%!  serve_message(+Error, -Text) is det.
%
%   The text print_message/2 would give for Error, on one line.

serve_message(E, Text) :-
    (   catch('$messages':translate_message(E, Lines, []), _, fail)
    ->  with_output_to(string(S0), print_message_lines(current_output, '', Lines)),
        split_string(S0, "\n", " \t", Parts0),
        exclude(==(""), Parts0, Parts),
        atomic_list_concat(Parts, '; ', A),
        atom_string(A, Text)
    ;   format(string(Text), "~q", [E])
    ).

                 /*******************************
                 *            UPLOAD            *
                 *******************************/

% The body of a refused upload is read and dropped when it is at most ten
% times the limit, so the client gets to read the answer (a client still
% sending when the connection closes sees a broken pipe, not the 413);
% a bigger one is not read at all.
drain(Request, Len, Limit) :-
    (   Len =< 10 * Limit, memberchk(input(In), Request)
    ->  set_stream(In, type(binary)),
        setup_call_cleanup(open_null_stream(Null),
                           catch(copy_stream_data(In, Null, Len), _, true),
                           close(Null))
    ;   true
    ).

%!  read_upload(+Request, +File, -Bytes) is det.
%
%   Copies the request's body to File (binary) and gives its length.
%   Throws serve_error(413, _) for a body over the upload limit or
%   without a Content-Length, serve_error(400, _) for an empty one or
%   one cut short.

read_upload(Request, File, Len) :-
    (   serve_config(upload_limit, Limit) -> true ; Limit = 20_000_000 ),
    (   memberchk(content_length(Len), Request)
    ->  true
    ;   serve_fail(413, "an upload needs a Content-Length")
    ),
    (   Len > Limit
    ->  format(string(M), "the upload has ~D bytes; the limit is ~D", [Len, Limit]),
        drain(Request, Len, Limit),
        serve_fail(413, M)
    ;   Len =:= 0
    ->  serve_fail(400, "the upload is empty")
    ;   true
    ),
    memberchk(input(In), Request),
    set_stream(In, type(binary)),
    setup_call_cleanup(open(File, write, Out, [type(binary)]),
                       copy_stream_data(In, Out, Len),
                       close(Out)),
    size_file(File, Got),
    (   Got =:= Len
    ->  true
    ;   serve_fail(400, "the upload was cut short")
    ).
