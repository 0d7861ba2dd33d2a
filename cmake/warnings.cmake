# SPDX-License-Identifier: GPL-3.0-or-later
# The flags of our own translation units, as INTERFACE targets that every meshpress target
# links (privately): warnings, and the sanitizer or fuzzer instrumentation. Nothing here is
# global, so a parent project's targets keep their own flags. Neither target is installed.

# Third-party headers are included as SYSTEM, so these apply to our code only.
add_library(meshpress_warnings INTERFACE)
add_library(meshpress::warnings ALIAS meshpress_warnings)
target_compile_options(meshpress_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${MESHPRESS_WERROR}>:-Werror>)

# Everything that links a sanitized library must link the runtime too: the executables link
# this target themselves, and the static libraries pass the link options on.
add_library(meshpress_sanitize INTERFACE)
add_library(meshpress::sanitize ALIAS meshpress_sanitize)
if(MESHPRESS_SANITIZE)
  target_compile_options(meshpress_sanitize INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(meshpress_sanitize INTERFACE -fsanitize=address,undefined)
endif()
if(MESHPRESS_FUZZ)
  target_compile_options(meshpress_sanitize INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  target_link_options(meshpress_sanitize INTERFACE -fsanitize=address,undefined)
endif()
