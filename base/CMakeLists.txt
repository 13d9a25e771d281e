# ricecal_base: what every layer shares — the error shape and the JSON input
# path. Nothing here knows DEM, statistics or rice.
add_library(ricecal_base json_text.cpp)
target_include_directories(ricecal_base PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(ricecal_base PUBLIC nlohmann_json::nlohmann_json PRIVATE ricecal_options)
