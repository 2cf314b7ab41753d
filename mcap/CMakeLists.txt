# MCAP files (mcap.dev): the container of the recorder's run.mcap. No DDS, no ROS.
add_library(viewplan_mcap STATIC src/crc32.cpp src/writer.cpp src/reader.cpp)
add_library(viewplan::mcap ALIAS viewplan_mcap)
target_include_directories(viewplan_mcap PUBLIC include)
target_compile_features(viewplan_mcap PUBLIC cxx_std_20)
viewplan_set_warnings(viewplan_mcap)
