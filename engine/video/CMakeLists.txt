# FFmpeg's libraries (Debian: libavformat-dev, libavcodec-dev, libswscale-dev, libavutil-dev), found
# through pkg-config and linked by their full paths like stb, so the installed package of the
# static module needs no find module for consumers: only the same libraries on their machine.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SKITTER_FFMPEG QUIET libavformat libavcodec libswscale libavutil)
if(NOT SKITTER_FFMPEG_FOUND)
  message(FATAL_ERROR "skitter::video needs FFmpeg's libavformat, libavcodec, libswscale and "
    "libavutil (pkg-config modules of the same names), which were not found. Install the Debian "
    "packages libavformat-dev libavcodec-dev libswscale-dev libavutil-dev, or configure with "
    "-DSKITTER_BUILD_VIDEO=OFF (which leaves out the game and skitter-view).")
endif()

skitter_add_module(video
  SOURCES
    src/video_writer.cpp
  HEADERS
    include/skitter/video.hpp
    include/skitter/video/error.hpp
    include/skitter/video/video_writer.hpp
  DEPENDS skitter::core)
target_include_directories(skitter_video PRIVATE ${SKITTER_FFMPEG_INCLUDE_DIRS})
target_link_libraries(skitter_video PRIVATE ${SKITTER_FFMPEG_LINK_LIBRARIES})
