:- module(plocrl_render_native,
          [ render_scene_native/6,      % +Id, +Highlight, +Outline, +Caption, +MaxWidth, +File
            render_objects_native/4     % +Id, +Objects, +Caption, +File
          ]).
:- use_module(native, []).   % loads plocrl4pl

/** <module> The foreign predicates of cpp/foreign/pl_render.cpp

Registered in this module by plocrl4pl (library(plocrl/native)). Nothing
here validates its arguments beyond the types: use library(plocrl/render)
and library(plocrl/objects).
*/

%!  render_scene_native(+Id, +Highlight, +Outline, +Caption, +MaxWidth, +File) is det.
%
%   Writes the picture of scene Id's segmentation: Highlight a list of
%   region numbers ([] = all), Outline `true` for the hulls and OBBs of
%   the highlighted regions, Caption a list of lines below the picture,
%   MaxWidth the widest picture in pixels (0: as rendered).
%
%   @error domain_error(picture_max_width, MaxWidth) for a negative width.

%!  render_objects_native(+Id, +Objects, +Caption, +File) is det.
%
%   Writes the picture of the objects found in scene Id, Objects a list
%   of object(Regions, Label); Caption as render_scene_native/6.
