# gzip_file.cmake: INPUT compressed to OUTPUT (which ends in .gz) the way Debian wants documentation
# and man pages: gzip -9 without a time stamp (-n), so that the package is reproducible.
#   cmake -DINPUT=<file> -DOUTPUT=<file.gz> -P gzip_file.cmake
cmake_minimum_required(VERSION 3.25)
string(REGEX REPLACE "\\.gz$" "" plain "${OUTPUT}")
file(COPY_FILE "${INPUT}" "${plain}")
execute_process(COMMAND gzip -n -9 -f "${plain}" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "gzip ${plain} failed")
endif()
