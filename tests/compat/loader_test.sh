#!/bin/sh
# loader_test.sh BUILD SRC WORK LOADER - the glad-style loader: on Mesa resolving through
# OSMesaGetProcAddress (glvnd's glXGetProcAddressARB needs a GLX context), on softgl through
# softgl-run and libGL.so.1's glXGetProcAddressARB, where libGL.so.1 and libOSMesa.so.8 must be
# one library.
build=$1 src=$2 work=$3 loader=$4 name=loader
. "$src/common.sh"
reference "$loader" --resolver osmesa
candidate "$softgl_run" "$loader" --resolver glx
grep -q 'are one library' "$work/candidate.log" || { cat "$work/candidate.log"; fail "libGL.so.1 and libOSMesa.so.8 are two libraries"; }
compare
