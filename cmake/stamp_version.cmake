# Writes the version header with the current git commit (run at every build, by the
# adrc_version target, so result files never carry a stale commit). The file is rewritten only
# when its content changes, so an unchanged commit recompiles nothing.
#   cmake -DSOURCE_DIR=… -DINPUT=version.h.in -DOUTPUT=…/version.h -DPROJECT_VERSION=x.y.z -P
# The commit gets "-dirty" when tracked files differ from it: results made with uncommitted
# code say so.
execute_process(
  COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE ADRC_GIT_COMMIT
  RESULT_VARIABLE rev_parse_status
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT rev_parse_status EQUAL 0 OR NOT ADRC_GIT_COMMIT)
  set(ADRC_GIT_COMMIT "unknown")
else()
  execute_process(
    COMMAND git status --porcelain --untracked-files=no
    WORKING_DIRECTORY ${SOURCE_DIR}
    OUTPUT_VARIABLE changes
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes)
    string(APPEND ADRC_GIT_COMMIT "-dirty")
  endif()
endif()
configure_file(${INPUT} ${OUTPUT} @ONLY)
