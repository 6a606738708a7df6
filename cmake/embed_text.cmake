# Writes OUTPUT, a header holding the text of INPUT as `inline constexpr char NAME[]`, so the shaders ship
# inside the binary yet live as .glsl files in the source tree. Run as: cmake -DINPUT= -DOUTPUT= -DNAME= -P
file(READ "${INPUT}" text)
file(WRITE "${OUTPUT}.tmp" "// Generated from ${INPUT} by cmake/embed_text.cmake; do not edit.\n#pragma once\n\ninline constexpr char ${NAME}[] = R\"glsl_text(${text})glsl_text\";\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
