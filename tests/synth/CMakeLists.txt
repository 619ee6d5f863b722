artis_add_test(MODULE synth NAME task_spec)
artis_add_test(MODULE synth NAME synthetic_task LINK opencv_imgproc opencv_videoio)
