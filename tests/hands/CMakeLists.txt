artis_add_test(MODULE hands NAME hand_tracker LINK artis::deep artis::io)
artis_add_test(MODULE hands NAME hand_pose_features LINK artis::deep artis::features artis::io artis::matching)
artis_add_test(MODULE hands NAME hand_motion_features LINK artis::deep artis::features artis::io)
artis_add_test(MODULE hands NAME hand_crop_features LINK artis::deep artis::features artis::io)
