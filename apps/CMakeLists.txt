# Thin command-line tools: parse, call the libraries, report. Built into build/bin/.
add_subdirectory(pack)
