# The videos are decoded with FFmpeg's libavformat and libavcodec in the test itself.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SKITTER_FFMPEG_TEST REQUIRED libavformat libavcodec libswscale libavutil)
skitter_add_test(skitter_video_tests SOURCES video_writer_test.cpp DEPENDS skitter::video)
target_include_directories(skitter_video_tests PRIVATE ${SKITTER_FFMPEG_TEST_INCLUDE_DIRS})
target_link_libraries(skitter_video_tests PRIVATE ${SKITTER_FFMPEG_TEST_LINK_LIBRARIES})
