# The core library: every pipeline stage, textures and framebuffers.
file(GLOB GLINT_CORE_SOURCES CONFIGURE_DEPENDS
  core/*.cpp simd/*.cpp pipeline/*.cpp texture/*.cpp framebuffer/*.cpp)
add_library(glint STATIC ${GLINT_CORE_SOURCES})
add_library(glint::glint ALIAS glint)
target_include_directories(glint PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(glint PUBLIC glint_isa Threads::Threads PRIVATE glint_warnings)

# Files: PNG images, OBJ/MTL models, scene files. No pipeline internals.
file(GLOB GLINT_IO_SOURCES CONFIGURE_DEPENDS io/*.cpp scene/*.cpp)
if(GLINT_IO_SOURCES)
  add_library(glint_io STATIC ${GLINT_IO_SOURCES})
  target_include_directories(glint_io PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(glint_io PUBLIC glint PNG::PNG nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader
    PRIVATE glint_warnings)
endif()

# Scene rendering on the public API (Phong materials, textures): used by the CLI and techniques.
file(GLOB GLINT_RENDER_SOURCES CONFIGURE_DEPENDS render/*.cpp)
if(GLINT_RENDER_SOURCES AND TARGET glint_io)
  add_library(glint_render STATIC ${GLINT_RENDER_SOURCES})
  target_include_directories(glint_render PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(glint_render PUBLIC glint glint_io PRIVATE glint_warnings)
endif()

# Debug views, pixel history, statistics formatting: used by the CLI, the viewer and the GL drop-in.
file(GLOB GLINT_INSPECT_SOURCES CONFIGURE_DEPENDS inspect/*.cpp)
if(GLINT_INSPECT_SOURCES AND TARGET glint_render)
  add_library(glint_inspect STATIC ${GLINT_INSPECT_SOURCES})
  target_include_directories(glint_inspect PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(glint_inspect PUBLIC glint glint_io glint_render PRIVATE glint_warnings)
endif()


# Reflection, refraction, Fresnel: built on the public API only.
file(GLOB GLINT_TECHNIQUE_SOURCES CONFIGURE_DEPENDS techniques/*.cpp)
if(GLINT_TECHNIQUE_SOURCES)
  add_library(glint_techniques STATIC ${GLINT_TECHNIQUE_SOURCES})
  target_include_directories(glint_techniques PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(glint_techniques PUBLIC glint glint_io glint_render PRIVATE glint_warnings)
endif()

# The live viewer (SDL2 window): only when SDL2 is installed (Debian libsdl2-dev).
find_package(SDL2 QUIET)
file(GLOB GLINT_VIEWER_SOURCES CONFIGURE_DEPENDS viewer/*.cpp)
if(GLINT_VIEWER_SOURCES AND TARGET glint_inspect AND TARGET glint_techniques AND SDL2_FOUND)
  add_library(glint_viewer STATIC ${GLINT_VIEWER_SOURCES})
  target_include_directories(glint_viewer PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(glint_viewer PUBLIC glint_inspect glint_techniques PRIVATE SDL2::SDL2 glint_warnings)
endif()

# GLSL shaders for the programmable pipeline: glslang front end, SPIRV-Tools optimizer, and
# glint's own SPIR-V translator and 8-lane interpreter. Built when glslang is installed.
find_package(SPIRV-Tools QUIET)
find_package(SPIRV-Tools-opt QUIET)
find_package(glslang QUIET)
file(GLOB GLINT_GLSL_SOURCES CONFIGURE_DEPENDS glsl/*.cpp)
if(GLINT_GLSL_SOURCES AND glslang_FOUND AND TARGET SPIRV-Tools-opt)
  add_library(glint_glsl STATIC ${GLINT_GLSL_SOURCES})
  target_include_directories(glint_glsl PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(glint_glsl PUBLIC glint PRIVATE glslang::glslang glslang::SPIRV
    glslang::glslang-default-resource-limits SPIRV-Tools-opt glint_warnings)
endif()

# The OpenGL 1.x / OSMesa drop-in: libOSMesa.so.8.
file(GLOB GLINT_GL_SOURCES CONFIGURE_DEPENDS gl/*.cpp)
if(GLINT_GL_SOURCES)
  add_library(glint_gl SHARED ${GLINT_GL_SOURCES})
  set_target_properties(glint_gl PROPERTIES OUTPUT_NAME OSMesa VERSION 8.0.0 SOVERSION 8
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(glint_gl PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(glint_gl PRIVATE GL_GLEXT_PROTOTYPES)
  target_link_libraries(glint_gl PRIVATE glint glint_warnings)
  # clang links sanitizer runtimes into executables only: a sanitized drop-in resolves them from
  # the program that loads it, so it cannot be linked with --no-undefined.
  if(NOT (GLINT_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang"))
    target_link_options(glint_gl PRIVATE -Wl,--no-undefined)
  endif()
  # GLINT_TRACE_PIXEL / GLINT_DUMP / GLINT_STATS (gl/debug_output.cpp). The static libraries'
  # own symbols stay inside libOSMesa.so.8: it exports the GL and OSMesa ABI only.
  target_link_libraries(glint_gl PRIVATE glint_inspect -Wl,--exclude-libs,ALL)
  # GLSL shader objects (src/gl/shader_*.cpp) need the GLSL compiler; glslang's and SPIRV-Tools'
  # symbols stay inside the library.
  if(TARGET glint_glsl)
    target_link_libraries(glint_gl PRIVATE glint_glsl -Wl,--exclude-libs,ALL)
  endif()
endif()

