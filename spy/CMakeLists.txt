# The lcm-spy plugin jar (mrslam_spy.jar, next to the types jar): draws occupancy_grid_t
# channels as images. zstd-jni is found at run time (reflection), so it is not needed here.
set(MRSLAM_SPY_JAR ${CMAKE_BINARY_DIR}/share/java/mrslam_spy.jar)
set(MRSLAM_SPY_JAR ${MRSLAM_SPY_JAR} PARENT_SCOPE)
set(spy_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/src/mrslam/spy/GridImage.java
  ${CMAKE_CURRENT_SOURCE_DIR}/src/mrslam/spy/GridPanel.java
  ${CMAKE_CURRENT_SOURCE_DIR}/src/mrslam/spy/OccupancyGridPlugin.java)
set(spy_class_dir ${CMAKE_CURRENT_BINARY_DIR}/classes)
add_custom_command(
  OUTPUT ${MRSLAM_SPY_JAR}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${spy_class_dir}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${spy_class_dir}
  COMMAND ${Java_JAVAC_EXECUTABLE} -Xlint:all -Werror -cp ${LCM_JAR}:${MRSLAM_LCM_JAR}
    -d ${spy_class_dir} ${spy_sources}
  COMMAND ${Java_JAR_EXECUTABLE} cf ${MRSLAM_SPY_JAR} -C ${spy_class_dir} .
  DEPENDS ${spy_sources} ${MRSLAM_LCM_JAR} mrslam_lcmtypes_jar
  COMMENT "javac the lcm-spy plugin, mrslam_spy.jar")
add_custom_target(mrslam_spy_jar ALL DEPENDS ${MRSLAM_SPY_JAR})
