# Writes the linker dynamic list OUT of the symbols that the object files OBJECTS (a list)
# use without defining, read with NM: the symbols an executable exports for a module built
# from those objects (-Wl,--dynamic-list). A listed symbol the executable lacks is ignored.
#   cmake -DNM=nm -DOBJECTS=a.o;b.o -DOUT=file -P DynamicList.cmake
execute_process(COMMAND ${NM} --undefined-only ${OBJECTS} OUTPUT_VARIABLE listing
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NM} --undefined-only failed on ${OBJECTS}")
endif()
string(REGEX MATCHALL "U [^\n]+" undefined "${listing}")
set(text "{\n")
foreach(line ${undefined})
  string(SUBSTRING "${line}" 2 -1 symbol)
  string(APPEND text "  \"${symbol}\";\n")
endforeach()
string(APPEND text "};\n")
file(WRITE ${OUT}.new "${text}")
file(COPY_FILE ${OUT}.new ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.new)
