% A small dataset with scene options of its own, for tests/prolog/test_learn.pl:
% two classes of the shared uw-objects, every 40th crop (2 or 3 a PDIS), a
% minimum region base of 40 and normal radius 4 that the dataset sets.
dataset(own_options,
        [ root(shared('data/uw-objects')),
          classes([ball, coffee_mug]),
          pattern('*_depthcrop.png'),
          file_step(40),
          crop(640, 480),
          companions([loc-'_loc.txt']),
          camera(kinect),
          scene_options([min_region_base(40), normal_radius(4)]),
          action(auto)
        ]).
