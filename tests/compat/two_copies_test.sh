#!/bin/sh
# two_copies_test.sh BUILD SRC WORK LOADER - why every compat name is a symlink to the one
# libsoftgl file and never a copy. The loader takes its context from libOSMesa.so.8 and its gl*
# functions from libGL.so.1. glibc's ld.so treats an object as already loaded when the file has
# the same device and inode, so through the symlinks of BUILD/compat both names are one library
# and the context is there for the gl* calls. Two copies of the same file are two objects, each
# with its own state, even with one SONAME: the gl* functions then come from a library in which
# no context was ever made current, and glGetString(GL_RENDERER) returns NULL.
build=$1 src=$2 work=$3 loader=$4 name=two_copies
. "$src/common.sh"
# (only the first lines of the loader's output matter here: whether the two names are one
# library and whether the gl* functions see the context; compat.loader checks the picture)
LD_LIBRARY_PATH=$build/compat "$loader" --resolver glx "$work/links.png" >"$work/links.log" 2>&1
grep -q 'are one library' "$work/links.log" || { cat "$work/links.log"; fail "symlinks gave two libraries"; }
grep -q '^GL_RENDERER=softgl' "$work/links.log" || { cat "$work/links.log"; fail "no context through the symlinks"; }
mkdir -p "$work/copies"
real=$(readlink -f "$build/compat/libOSMesa.so.8")
cp "$real" "$work/copies/libOSMesa.so.8"
cp "$real" "$work/copies/libGL.so.1"
if LD_LIBRARY_PATH=$work/copies "$loader" --resolver glx "$work/copies.png" >"$work/copies.log" 2>&1; then
    cat "$work/copies.log"
    fail "two copies of libsoftgl behaved as one: this test's reasoning no longer holds"
fi
cat "$work/copies.log"
grep -q 'are two libraries' "$work/copies.log" || fail "copies were not loaded as two libraries"
grep -q 'GL_RENDERER) is NULL' "$work/copies.log" || fail "the copies failed for another reason"

# A softgl-glut program (DT_NEEDED libsoftgl-glut.so.0, libsoftgl.so.0) that dlopens
# libOSMesa.so.8 through the compat directory, as a plugin or a loader inside it would: the
# handle is the libsoftgl already loaded, its OSMesa functions the ones the program calls.
cat >"$work/glut_dlopen.c" <<'PROG'
#include <GL/glut.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>
int main(void)
{
    void *self = dlopen("libsoftgl.so.0", RTLD_NOW | RTLD_NOLOAD);
    void *osmesa = dlopen("libOSMesa.so.8", RTLD_NOW);
    if (!self || !osmesa) {
        printf("dlopen: %s\n", dlerror());
        return 1;
    }
    OSMESAproc direct = (OSMESAproc)OSMesaGetCurrentContext, found;
    void *sym = dlsym(osmesa, "OSMesaGetCurrentContext");
    memcpy(&found, &sym, sizeof found);
    glutInitWindowSize(8, 8); /* a softgl-glut call, so the program really needs that library */
    printf("%s\n", self == osmesa && found == direct ? "one library" : "two libraries");
    return self == osmesa && found == direct ? 0 : 1;
}
PROG
flags=$(PKG_CONFIG_PATH=$build pkg-config --cflags --libs softgl-glut softgl) || fail "no softgl-glut.pc in $build"
cc -std=c11 "$work/glut_dlopen.c" $flags -ldl -o "$work/glut_dlopen" || fail "cannot build the softgl-glut program"
LD_LIBRARY_PATH=$build/compat "$work/glut_dlopen" || fail "softgl-glut and libOSMesa.so.8 are two libraries"
echo "symlinks: one library; copies: two libraries, two states; softgl-glut + dlopen(libOSMesa.so.8): one library"
