# The pixel test of the renderer (e2e: it is what the issue's acceptance names), the unit
# tests of the scene assembly and the video writer, and a run of mrslam-render on LCM.
mrslam_add_catch_test(render_renderer_test e2e SOURCES renderer_test.cc
  LIBS mrslam::render opencv_imgcodecs opencv_imgproc)
mrslam_add_catch_test(render_unit_test tools SOURCES run_view_test.cc video_recorder_test.cc
  LIBS mrslam::render opencv_imgcodecs opencv_imgproc opencv_videoio)
if(TARGET mrslam-render)
  mrslam_add_catch_test(render_process_test e2e SOURCES render_process_test.cc
    LIBS mrslam::render mrslam::scenario nlohmann_json::nlohmann_json opencv_imgcodecs
    opencv_videoio NETNS)
  # Stands in for merge, decide and nav: publishes a merged map, frontiers, a path, a target.
  add_executable(render_fake_publisher fake_run_publisher.cc)
  target_link_libraries(render_fake_publisher PRIVATE mrslam::lcmio mrslam::scenario)
  add_dependencies(render_process_test mrslam-render mrslam-sim render_fake_publisher)
endif()

# The `render:` section reader of the process.
if(TARGET mrslam_render_options)
  mrslam_add_catch_test(render_options_test tools SOURCES render_options_test.cc
    LIBS mrslam::render_options)
endif()
