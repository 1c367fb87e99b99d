:- module(plocrl_baseline_native,
          [ baseline_descriptor_native/2,       % +Id, -Vector
            baseline_descriptor_names_native/1, % -Names
            svm_classify_native/7,              % +TrainX, +TrainY, +Folds, +TestX, +Grid, -Predicted, -Choice
            region_objects_native/3,            % +Id, +Divisor, -Objects
            region_boxes_native/3               % +Id, +Boxes, -Owners
          ]).
:- use_module(native, []).   % loads plocrl4pl

/** <module> The baseline's and scene labelling's foreign predicates

The predicates of cpp/foreign/pl_baseline.cpp, registered in this module
by plocrl4pl (library(plocrl/native)). Nothing here validates its
arguments beyond the types: use
library(plocrl/baseline) and library(plocrl/scene_labels).
*/

%!  baseline_descriptor_native(+Id, -Vector) is det.
%
%   The depth descriptor (cpp/core/descriptor.hpp) of registered scene Id,
%   a list of floats in the order of baseline_descriptor_names_native/1.

%!  svm_classify_native(+TrainX, +TrainY, +Folds, +TestX, +Grid, -Predicted, -Choice) is det.
%
%   Trains the RBF SVM (cpp/core/svm_baseline.hpp) on the vectors TrainX
%   with integer labels TrainY and fold ids Folds (`[]`: round robin),
%   searching Grid (`default` or grid(CValues, GammaValues)), and
%   predicts TestX. Choice is svm(C, Gamma, CvAccuracy, NFolds).

%!  region_objects_native(+Id, +Divisor, -Objects) is det.
%!  region_boxes_native(+Id, +Boxes, -Owners) is det.
%
%   Per region of scene Id, in order: its majority object (label //
%   Divisor, -1 = none) of a labelled PCD; the 0-based index of the box
%   b(Top, Bottom, Left, Right) holding most of its pixels, -1 = none.
