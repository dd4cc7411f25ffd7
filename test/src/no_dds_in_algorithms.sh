#!/bin/sh
# The algorithm libraries are plain libraries: none of them may need Cyclone DDS or the gpipm runtime, directly or
# through another library (ldd lists both). Arguments: the libraries' files.
status=0
for lib in "$@"; do
  if [ ! -f "$lib" ]; then echo "no such library: $lib"; status=1; continue; fi
  needs=$(ldd "$lib" | grep -oE 'lib(ddsc|gpipm_runtime)[^ ]*' | sort -u | tr '\n' ' ')
  if [ -n "$needs" ]; then echo "$lib needs $needs(an algorithm library must not need DDS)"; status=1
  else echo "$lib: no DDS"; fi
done
exit $status
