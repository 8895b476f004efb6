# fingerjoint::view3d - the VTK 3D view of the stereo setup (scene3d: VTK only; view3d_widget: the
# Qt 6 QOpenGLWidget around vtkGenericOpenGLRenderWindow). Only the VTK modules needed, never
# VTK's Qt modules (Debian builds them for Qt 5). Debian's VTK config needs MPI's C interface.
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 COMPONENTS
  CommonCore CommonDataModel FiltersSources InteractionStyle RenderingCore RenderingFreeType
  RenderingOpenGL2)
if(NOT VTK_FOUND)
  message(STATUS "VTK 9 not found (libvtk9-dev): the GUI is built without the 3D view")
  return()
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS OpenGLWidgets)

add_library(fj_view3d scene3d.cpp view3d_legend.cpp view3d_widget.cpp)
set_target_properties(fj_view3d PROPERTIES AUTOMOC ON)
target_include_directories(fj_view3d PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fj_view3d
  PUBLIC fj_stereo fj_stability Qt6::OpenGLWidgets
    VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2
  PRIVATE VTK::CommonDataModel VTK::FiltersSources VTK::InteractionStyle VTK::RenderingFreeType)
# The object factories of RenderingOpenGL2, InteractionStyle and RenderingFreeType (without them
# vtkRenderer::New() gives an abstract renderer and text actors draw nothing).
vtk_module_autoinit(TARGETS fj_view3d MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
fj_set_warnings(fj_view3d)
