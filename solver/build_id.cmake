# Writes OUT with the build's identity, read by solver/src/run_info.cpp:
#   FVPM_SOURCE_HASH  the SHA-256 (16 hex digits) of the solver's sources, solver/**/*.cpp and *.hpp,
#                     names and contents: it names the code that made a result even with
#                     uncommitted edits, and the harness reuses a run folder only when it matches;
#   FVPM_GIT_REVISION HEAD (12 digits), or "unknown" outside a git checkout.
# Run at every build by CMakeLists.txt (target fvpm_build_id):
#   cmake -DSOURCE_DIR=<repo> -DOUT=<header> -P solver/build_id.cmake
# OUT is rewritten only when it changes, so a build recompiles run_info.cpp only after an edit
# of the solver or a commit.
file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/solver/*.cpp ${SOURCE_DIR}/solver/*.hpp)
list(SORT files)
set(listing "")
foreach(f IN LISTS files)
  file(SHA256 ${SOURCE_DIR}/${f} h)
  string(APPEND listing "${f} ${h}\n")
endforeach()
string(SHA256 total "${listing}")
string(SUBSTRING ${total} 0 16 short)
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_status)
if(NOT git_status EQUAL 0 OR NOT revision)
  set(revision "unknown")
endif()
file(WRITE ${OUT}.tmp "#define FVPM_SOURCE_HASH \"${short}\"\n#define FVPM_GIT_REVISION \"${revision}\"\n")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.tmp)
