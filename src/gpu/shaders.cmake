# GLSL shaders (.comp, .vert, .frag: the stage follows the extension) -> SPIR-V -> a
# generated .cpp that embeds every module, so the
# executable needs no shader files at run time (docs/gpu.md "Shader build").
#
#   igacast_add_shader(SOURCE file.comp|.vert|.frag [NAME name] [DEFINES A=1 B=2 ...])
#       one SPIR-V module, found at run time as embeddedShader("name")
#       (default name: the file's stem).
#   igacast_add_scalar_shaders(SOURCE file.comp|.vert|.frag [NAME name] [DEFINES ...])
#       the same source twice: "<stem>_float" with -DSCALAR=float -DSCALAR_IS_DOUBLE=0
#       and "<stem>_double" with -DSCALAR=double -DSCALAR_IS_DOUBLE=1 (the preprocessor
#       cannot compare type names, hence the second define); NAME replaces the stem
#       (a variant of the same source with other DEFINES).
#   igacast_embed_shaders(TARGET target)
#       after every add: generates embedded_shaders.cpp and adds it to `target`.
#
# Each module is compiled by glslc (GLSL 4.60, Vulkan 1.3, -I shaders/ for #include,
# a depfile so that editing an included .glsl rebuilds it) into a temporary file,
# checked by spirv-val, and only then renamed into place: a module that fails
# validation never looks up to date to the next build.

# Not COMPONENTS glslc: a missing glslc should get the message below, not FindVulkan's.
find_package(Vulkan REQUIRED)
find_program(IGACAST_GLSLC NAMES glslc HINTS ${Vulkan_GLSLC_EXECUTABLE})
find_program(IGACAST_SPIRV_VAL NAMES spirv-val)
if(NOT IGACAST_GLSLC)
  message(FATAL_ERROR "igacast: glslc not found; it compiles src/gpu/shaders at build time "
                      "(Debian: apt-get install glslc, or run scripts/setup.sh)")
endif()
if(NOT IGACAST_SPIRV_VAL)
  message(FATAL_ERROR "igacast: spirv-val not found; it validates every compiled shader "
                      "(Debian: apt-get install spirv-tools, or run scripts/setup.sh)")
endif()

set(IGACAST_SHADER_DIR ${CMAKE_CURRENT_LIST_DIR}/shaders)
set(IGACAST_SPV_DIR ${CMAKE_CURRENT_BINARY_DIR}/spv)
set(IGACAST_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_spv.cmake)
# No -O: glslc's optimizer (spirv-opt) contracts an unmarked a*b+c into an Fma
# instruction (seen with shaderc 2023.2), which a GPU that fuses would then round
# once where the CPU reference (-ffp-contract=off) rounds twice. Unoptimized SPIR-V
# keeps the source's operations; the driver's compiler optimizes it anyway.
set(IGACAST_GLSLC_FLAGS --target-env=vulkan1.3 -std=460 -O0 -Werror)
# The kernel's limits have one definition each, in src/kernel/; every shader gets them
# as macros (types.glsl, options.glsl, face_hits.glsl, face_miss.glsl, walk.glsl), and a change there
# reconfigures. Each entry: header, constant, macro.
set(_kernel_constants
  types.h kMaxDegree IGACAST_MAX_DEGREE
  options.h kMaxIsovalues IGACAST_MAX_ISOVALUES
  face_hits.h kMaxFaceHits IGACAST_MAX_FACE_HITS
  face_hits.h kFacePolishSteps IGACAST_FACE_POLISH_STEPS
  face_miss.h kFaceMissLevels IGACAST_FACE_MISS_LEVELS
  walk.h kMaxPendingHits IGACAST_MAX_PENDING_HITS
  walk.h kMaxOpenCells IGACAST_MAX_OPEN_CELLS)
while(_kernel_constants)
  list(POP_FRONT _kernel_constants _header _name _macro)
  set(_file ${PROJECT_SOURCE_DIR}/src/kernel/${_header})
  file(STRINGS ${_file} _line REGEX "inline constexpr int ${_name} = [0-9]+;")
  string(REGEX MATCH "${_name} = ([0-9]+)" _match "${_line}")
  set(_value "${CMAKE_MATCH_1}")  # before if(MATCHES), which sets CMAKE_MATCH_1 again
  if(NOT _value MATCHES "^[0-9]+$")
    message(FATAL_ERROR "igacast: no 'inline constexpr int ${_name} = N;' in ${_file}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_file})
  list(APPEND IGACAST_GLSLC_FLAGS -D${_macro}=${_value})
endwhile()

function(igacast_add_shader)
  cmake_parse_arguments(arg "" "SOURCE;NAME" "DEFINES" ${ARGN})
  if(NOT arg_SOURCE)
    message(FATAL_ERROR "igacast_add_shader: SOURCE is required")
  endif()
  get_filename_component(src ${arg_SOURCE} ABSOLUTE BASE_DIR ${IGACAST_SHADER_DIR})
  if(NOT arg_NAME)
    get_filename_component(arg_NAME ${src} NAME_WE)
  endif()
  if(NOT arg_NAME MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "igacast_add_shader: name '${arg_NAME}' is not an identifier")
  endif()
  get_property(names GLOBAL PROPERTY IGACAST_SHADER_NAMES)
  if(arg_NAME IN_LIST names)
    message(FATAL_ERROR "igacast_add_shader: a shader named '${arg_NAME}' exists already")
  endif()

  # The stage follows the file's extension.
  get_filename_component(ext ${src} LAST_EXT)
  if(ext STREQUAL ".comp")
    set(stage compute)
  elseif(ext STREQUAL ".vert")
    set(stage vertex)
  elseif(ext STREQUAL ".frag")
    set(stage fragment)
  else()
    message(FATAL_ERROR "igacast_add_shader: '${arg_SOURCE}' is not .comp, .vert or .frag")
  endif()

  set(spv ${IGACAST_SPV_DIR}/${arg_NAME}.spv)
  set(tmp ${spv}.tmp)
  set(dep ${IGACAST_SPV_DIR}/${arg_NAME}.d)
  set(defines "")
  foreach(d IN LISTS arg_DEFINES)
    list(APPEND defines -D${d})
  endforeach()
  file(MAKE_DIRECTORY ${IGACAST_SPV_DIR})
  add_custom_command(
    OUTPUT ${spv}
    COMMAND ${IGACAST_GLSLC} ${IGACAST_GLSLC_FLAGS} -fshader-stage=${stage} -I
            ${IGACAST_SHADER_DIR} ${defines} -MD -MF ${dep} -MT ${spv} -o ${tmp} ${src}
    COMMAND ${IGACAST_SPIRV_VAL} --target-env vulkan1.3 ${tmp}
    COMMAND ${CMAKE_COMMAND} -E rename ${tmp} ${spv}
    MAIN_DEPENDENCY ${src}
    DEPFILE ${dep}
    COMMENT "glslc + spirv-val: ${arg_NAME}.spv"
    VERBATIM)
  set_property(GLOBAL APPEND PROPERTY IGACAST_SHADER_NAMES ${arg_NAME})
  set_property(GLOBAL APPEND PROPERTY IGACAST_SHADER_FILES ${spv})
endfunction()

function(igacast_add_scalar_shaders)
  cmake_parse_arguments(arg "" "SOURCE;NAME" "DEFINES" ${ARGN})
  get_filename_component(stem ${arg_SOURCE} NAME_WE)
  if(arg_NAME)
    set(stem ${arg_NAME})
  endif()
  igacast_add_shader(SOURCE ${arg_SOURCE} NAME ${stem}_float
                     DEFINES SCALAR=float SCALAR_IS_DOUBLE=0 ${arg_DEFINES})
  igacast_add_shader(SOURCE ${arg_SOURCE} NAME ${stem}_double
                     DEFINES SCALAR=double SCALAR_IS_DOUBLE=1 ${arg_DEFINES})
endfunction()

function(igacast_embed_shaders)
  cmake_parse_arguments(arg "" "TARGET" "" ${ARGN})
  get_property(names GLOBAL PROPERTY IGACAST_SHADER_NAMES)
  get_property(files GLOBAL PROPERTY IGACAST_SHADER_FILES)
  # The list goes to the script in a file: a list on a command line would be split.
  set(manifest ${IGACAST_SPV_DIR}/manifest.txt)
  set(lines "")
  foreach(n f IN ZIP_LISTS names files)
    string(APPEND lines "${n} ${f}\n")
  endforeach()
  file(WRITE ${manifest}.new "${lines}")
  file(COPY_FILE ${manifest}.new ${manifest} ONLY_IF_DIFFERENT)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DMANIFEST=${manifest} -DOUTPUT=${out} -P ${IGACAST_EMBED_SCRIPT}
    DEPENDS ${files} ${manifest} ${IGACAST_EMBED_SCRIPT}
    COMMENT "embedding the SPIR-V modules: ${names}"
    VERBATIM)
  target_sources(${arg_TARGET} PRIVATE ${out})
endfunction()
