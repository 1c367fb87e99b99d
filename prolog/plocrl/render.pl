:- module(plocrl_render,
          [ scene_picture/3,            % +Scene, +File, +Options
            scene_grid/3,               % +Scene, +DepthFile, -Grid
            png_size/3                  % +File, -Width, -Height
          ]).
:- autoload(library(error), [must_be/2, domain_error/2]).
:- autoload(library(lists), [member/2]).
:- autoload(library(option), [option/3]).
:- autoload(library(apply), [maplist/2]).
:- use_module(library(plocrl), [scene_id/2, scene_region_count/2]).
:- use_module(render_native, [render_scene_native/6]).
:- use_module(grid_native, [scene_grid_native/6]).
:- use_module(library(plocrl/input_file), [must_be_regular_file/1]).

/** <module> Pictures of a segmentation, with regions highlighted

The picture of a scene's segmentation (report Figure 4.2): every region in
its legend colour with its number, the 30-colour legend below; the regions
an explanation names highlighted (the rest dimmed to 30 percent) with their
convex hulls (white) and oriented bounding boxes (the region's colour)
projected back onto the depth grid (cpp/core/render_overlay.hpp); optionally
a caption below it (cpp/core/render_caption.hpp) and a width limit. Used
by library(plocrl/classify) and library(plocrl/report).

The foreign predicates are those of cpp/foreign/pl_render.cpp and
pl_grid.cpp, imported from library(plocrl/render_native) and
library(plocrl/grid_native).
*/

%!  scene_picture(+Scene, +File, +Options) is det.
%
%   Writes the PNG picture of Scene's segmentation to File, atomically.
%   Options:
%
%     - highlight(+Regions): regions r(Id, N) or numbers N to highlight;
%       `all` (default) highlights every region and dims none.
%     - outline(+Bool): draw the highlighted regions' hulls and OBBs
%       (default `true`).
%     - caption(+Lines): lines of text (atoms or strings) written below
%       the picture, wrapped at spaces to its width (default none).
%       Characters the picture's font lacks are drawn as `?`: pass
%       `+/-` for `±`.
%     - max_width(+Pixels): the widest picture; a wider one is scaled
%       down, keeping its aspect, before the caption is added (default
%       0: as rendered, a crop enlarged to the legend's 375 pixels).
%
%   The frame is segmented again to find each region's pixels (the cache
%   keeps points only); for a crop this takes some milliseconds, for a
%   640x480 frame about a tenth of a second.
%
%   @error existence_error(scene, Id) for an unknown scene.
%   @error existence_error(region, r(Id, N)) for a region it does not have.
%   @error domain_error(region_of_scene(Id), R) for a region of another scene.

:- det(scene_picture/3).

scene_picture(Scene, File, Options) :-
    must_be(list, Options),
    must_be(atom, File),
    scene_id(Scene, Id),
    option(highlight(H), Options, all),
    option(outline(Outline), Options, true),
    must_be(boolean, Outline),
    option(caption(Caption), Options, []),
    must_be(list(text), Caption),
    option(max_width(MaxWidth), Options, 0),
    must_be(nonneg, MaxWidth),
    highlight_numbers(H, Id, Ns),
    render_scene_native(Id, Ns, Outline, Caption, MaxWidth, File).

highlight_numbers(all, _, []) :- !.
highlight_numbers(H, Id, Ns) :-
    must_be(list, H),
    findall(N, ( member(R, H), region_number_(R, Id, N) ), Ns0),
    sort(Ns0, Ns),
    (   Ns == []
    ->  domain_error(non_empty_highlight, H)
    ;   true
    ).

region_number_(N, _, N) :- integer(N), !.
region_number_(r(Id, N), Id, N) :- integer(N), !.
region_number_(R, Id, _) :-
    domain_error(region_of_scene(Id), R).

%!  scene_grid(+Scene, +DepthFile, -Grid) is det.
%
%   Grid is grid(Width, Height, Scale, Runs): the scene's grid (the
%   organized cloud's columns and rows, after any sub-sampling step),
%   the enlargement the label picture of scene_picture/3 uses (grid
%   pixel (C, R) fills the Scale x Scale block at (Scale*C, Scale*R),
%   the legend's 40 rows below), and the grid row by row as Label-Count
%   runs: Label the region number, 0 for a point in no region, -1 for no
%   reading. DepthFile gets a grey picture of the depth (near bright,
%   no reading black) at the same scale, without the legend, atomically.
%   A page lays the two pictures side by side and tells the region under
%   the pointer from the runs.
%
%   The frame is segmented again, as for scene_picture/3.
%
%   @error existence_error(scene, Id) for an unknown scene.

:- det(scene_grid/3).

scene_grid(Scene, DepthFile, grid(W, H, S, Runs)) :-
    must_be(atom, DepthFile),
    scene_id(Scene, Id),
    scene_grid_native(Id, DepthFile, W, H, S, Runs).

%!  png_size(+File, -Width, -Height) is semidet.
%
%   True when File starts with the PNG signature and an IHDR chunk;
%   Width and Height are the image's. Tests use it to check that a
%   picture is a real PNG without decoding it.
%   @error domain_error(regular_file, File) for a FIFO, device, ...

png_size(File, W, H) :-
    must_be_regular_file(File),
    setup_call_cleanup(open(File, read, In, [type(binary)]),
                       ( length(Bytes, 24), maplist(get_byte(In), Bytes) ),
                       close(In)),
    Bytes = [137, 80, 78, 71, 13, 10, 26, 10, _, _, _, _, 0'I, 0'H, 0'D, 0'R,
             W1, W2, W3, W4, H1, H2, H3, H4],
    W is W1 << 24 + W2 << 16 + W3 << 8 + W4,
    H is H1 << 24 + H2 << 16 + H3 << 8 + H4.

%@ ?- scene_open('data/uw-objects/ball/ball_1/ball_1_1_10_depthcrop.png', S, []),
%@    scene_picture(S, '/tmp/ball.png', [highlight([1])]), png_size('/tmp/ball.png', W, H).
