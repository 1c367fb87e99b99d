:- module(plocrl_objects_native,
          [ scene_region_boxes_native/2,    % +Id, -Boxes
            scene_objects_native/3,         % +Id, +Params, -Objects
            frame_load_native/2,            % +Id, -ValidPoints
            scene_crop_regions_native/3     % +Id, +Boxes, -Crops
          ]).
:- use_module(native, []).   % loads plocrl4pl

/** <module> The foreign predicates of cpp/foreign/pl_objects.cpp

Registered in this module by plocrl4pl (library(plocrl/native)). Nothing
here validates its arguments beyond the types: use
library(plocrl/objects).
*/

%!  scene_region_boxes_native(+Id, -Boxes) is det.
%
%   box(Top, Bottom, Left, Right) of each region 1..n of scene Id,
%   1-based inclusive full-frame pixels, clamped to the frame;
%   box(0, 0, 0, 0) for a region without a point in front of the camera.

%!  scene_objects_native(+Id, +Params, -Objects) is det.
%
%   Params is params(MinHeight, MaxHeight, Below, Contact, MaxExtent,
%   MinArea); Objects the object candidates of scene Id, each
%   object(Numbers, box(Top, Bottom, Left, Right)); [] for a scene
%   without support.

%!  frame_load_native(+Id, -ValidPoints) is det.
%
%   Loads scene Id's frame as its segmentation does and keeps nothing:
%   the classify bench times the load apart from the segmentation.

%!  scene_crop_regions_native(+Id, +Boxes, -Crops) is det.
%
%   For each box of Boxes, the numbers of the regions whose image box
%   lies inside it, increasing.
