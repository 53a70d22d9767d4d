# Target-scoped compiler settings. Every Turmell target calls turmell_target_settings(); nothing
# here edits global flags.

add_library(turmell_warnings INTERFACE)
add_library(Turmell::warnings ALIAS turmell_warnings)
target_compile_options(turmell_warnings INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic>
  $<$<AND:$<BOOL:${TURMELL_WERROR}>,$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>>:-Werror>)

add_library(turmell_sanitizers INTERFACE)
add_library(Turmell::sanitizers ALIAS turmell_sanitizers)
if(TURMELL_SANITIZE)
  target_compile_options(turmell_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(turmell_sanitizers INTERFACE -fsanitize=address,undefined)
endif()

# Full RELRO and immediate binding for every program: the hardening Debian asks of packaged
# binaries (lintian: hardening-no-bindnow). Link options only, so the compile cache is shared.
add_library(turmell_hardening INTERFACE)
add_library(Turmell::hardening ALIAS turmell_hardening)
target_link_options(turmell_hardening INTERFACE LINKER:-z,relro LINKER:-z,now)

# Debug and test builds keep asserts on; release builds of the libraries keep them too, because
# they guard programmer mistakes that must never reach a patient's data silently.
function(turmell_target_settings target)
  target_link_libraries(${target} PRIVATE Turmell::warnings Turmell::sanitizers Turmell::hardening)
  target_compile_features(${target} PUBLIC cxx_std_20)
  if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${target} PRIVATE -UNDEBUG)
  endif()
endfunction()
