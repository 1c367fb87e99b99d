% plocrl scene manifest: scene(Id, File, Options).
scene(cereal_box_1_1_105, '../../../../data/uw-objects/cereal_box/cereal_box_1/cereal_box_1_1_105_depthcrop.png', [min_region_base(175)]).
scene(cereal_box_1_1_145, '../../../../data/uw-objects/cereal_box/cereal_box_1/cereal_box_1_1_145_depthcrop.png', [min_region_base(175)]).
scene(coffee_mug_1_1_15, '../../../../data/uw-objects/coffee_mug/coffee_mug_1/coffee_mug_1_1_15_depthcrop.png', [min_region_base(175)]).
scene(coffee_mug_1_1_5, '../../../../data/uw-objects/coffee_mug/coffee_mug_1/coffee_mug_1_1_5_depthcrop.png', [min_region_base(175)]).
