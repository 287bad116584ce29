# parkbot_ui: widgets, map, item models. Never opens a socket or a database itself.
add_library(parkbot_ui STATIC
  main_window.cpp
  about_dialog.cpp
  include/parkbot/ui/main_window.hpp
  include/parkbot/ui/about_dialog.hpp
)
target_include_directories(parkbot_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(parkbot_ui PUBLIC parkbot_core Qt6::Widgets)
set_target_properties(parkbot_ui PROPERTIES AUTOMOC ON)
target_compile_definitions(parkbot_ui PRIVATE PARKBOT_VERSION_STRING="${PROJECT_VERSION}")
parkbot_set_warnings(parkbot_ui)
