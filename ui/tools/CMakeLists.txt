# parkbot_ui_tools: the field editor on the map: drawing and editing tools, their undo
# commands, the field layer with its handles, the problems panel, the edit-mode controller
# and the field library dialog (through parkbot_records; the app passes the library).
add_library(parkbot_ui_tools STATIC
  field_commands.cpp
  handles_item.cpp
  field_layer.cpp
  draw_ring_tool.cpp
  edit_tool.cpp
  vertex_coordinate_dialog.cpp
  problems_panel.cpp
  field_editor_controller.cpp
  field_library_dialog.cpp
  ../include/parkbot/ui/tools/field_commands.hpp
  ../include/parkbot/ui/tools/handles_item.hpp
  ../include/parkbot/ui/tools/field_layer.hpp
  ../include/parkbot/ui/tools/draw_ring_tool.hpp
  ../include/parkbot/ui/tools/edit_tool.hpp
  ../include/parkbot/ui/tools/vertex_coordinate_dialog.hpp
  ../include/parkbot/ui/tools/problems_panel.hpp
  ../include/parkbot/ui/tools/field_editor_controller.hpp
  ../include/parkbot/ui/tools/field_library_dialog.hpp
)
target_include_directories(parkbot_ui_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(parkbot_ui_tools PUBLIC parkbot_ui_models parkbot_ui_map parkbot_records parkbot_core Qt6::Widgets)
set_target_properties(parkbot_ui_tools PROPERTIES AUTOMOC ON)
parkbot_set_warnings(parkbot_ui_tools)
