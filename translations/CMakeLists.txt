# Translations of the user interface (ui/, ui/labelling/ and ui/view3d/). lrelease runs in every
# build and the .qm files are embedded into fj_ui's resources under :/i18n, where installTranslators() and the
# patient window look for them, so nothing is installed beside the executables.
# lupdate runs only on request, never in a normal build:
#   cmake --build build --target update_translations
# rescans the sources and updates the .ts files in this folder (then translate in Linguist).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core LinguistTools)

file(GLOB fj_translated_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h
  ${PROJECT_SOURCE_DIR}/ui/labelling/*.cpp ${PROJECT_SOURCE_DIR}/ui/labelling/*.h
  ${PROJECT_SOURCE_DIR}/ui/view3d/*.cpp ${PROJECT_SOURCE_DIR}/ui/view3d/*.h)

# Source locations are left out of the .ts files so that an edit elsewhere in a source file does
# not change them (several people edit ui/ at the same time).
qt6_add_translations(fj_ui
  TS_FILES fingerjoint_da.ts fingerjoint_de.ts
  RESOURCE_PREFIX /i18n
  SOURCES ${fj_translated_sources}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/core
  LUPDATE_OPTIONS -locations none
  LRELEASE_OPTIONS -silent)

if(FJ_BUILD_TESTS)
  # The Danish translation must be complete: no entry left unfinished.
  add_test(NAME translations_complete
    COMMAND ${CMAKE_COMMAND} -DTS_FILE=${CMAKE_CURRENT_SOURCE_DIR}/fingerjoint_da.ts
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_complete.cmake)
endif()
