meaning(dataset(fixture_report, [camera(kinect), cloud_step(1), scene_options([min_region_base(175)])]), 'specs/config5.b', folder, 1, 1, 100, false, [noise=10]).
