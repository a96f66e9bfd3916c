#!/usr/bin/env python3
"""check_glxml.py - softgl against the Khronos registry (gl.xml): names, exports, headers.

usage:
  check_glxml.py generated ROOT REGISTRY
      glext.h, proc_table.c and gl_aliases.c equal what tools/gen_gl.py generates now
  check_glxml.py names ROOT REGISTRY NM LIBSOFTGL RESOLVE...
      every core command of the claimed GL version and every command of every advertised
      extension is an exported dynamic symbol of LIBSOFTGL and resolves through
      OSMesaGetProcAddress, glXGetProcAddressARB and glXGetProcAddress in each RESOLVE
      program (glxml_resolve.c, linked shared and static); GL_VERSION and GL_EXTENSIONS say
      what src/api/gl_extensions.txt claims
  check_glxml.py gl_h ROOT NM LIBSOFTGL
      every function include/GL/gl.h and include/GL/osmesa.h declare is exported
  check_glxml.py compile ROOT REGISTRY CC WORKDIR
      programs that define __gl_h_ / __GL_H__ the way glad and GLEW do keep softgl's gl.h
      out; gl.h + glext.h with GL_GLEXT_PROTOTYPES compile with -Wall -Wextra -Werror; the
      GL_<extension> macros exist for the advertised extensions and for no other

Exit status: 0 pass, 1 failure, 77 gl.xml missing (ctest's SKIP_RETURN_CODE).
"""
import importlib.util
import os
import re
import subprocess
import sys


def load_gen(root):
    spec = importlib.util.spec_from_file_location("gen_gl", os.path.join(root, "tools", "gen_gl.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def need_registry(path):
    if not os.path.isfile(path):
        print("SKIP: %s not found (Debian package khronos-api)" % path)
        sys.exit(77)


def exported(nm, lib):
    out = subprocess.run([nm, "-D", "--defined-only", lib], check=True, capture_output=True,
                         text=True).stdout
    return {line.split()[-1] for line in out.splitlines() if len(line.split()) >= 3}


def show(title, names, why=None):
    print("%s (%d):" % (title, len(names)))
    for n in sorted(names):
        print("    %s%s" % (n, "  [%s]" % why[n] if why and n in why else ""))


def cmd_generated(root, registry):
    need_registry(registry)
    r = subprocess.run([sys.executable, os.path.join(root, "tools", "gen_gl.py"), "--check",
                        "--registry", registry, "--root", root])
    return r.returncode


def cmd_names(root, registry, nm, lib, resolvers):
    need_registry(registry)
    gen = load_gen(root)
    reg = gen.Registry(registry)
    claims = gen.Claims(os.path.join(root, gen.INPUT))
    need = gen.required_names(reg, claims)
    exp = exported(nm, lib)
    ok = True

    not_exported = {n for n in need if n not in exp}
    if not_exported:
        ok = False
        show("FAIL: required by GL %s or an advertised extension, not exported by %s"
             % (claims.version, os.path.basename(lib)), not_exported, need)

    names = "\n".join(sorted(need)) + "\n"
    for prog in resolvers:
        r = subprocess.run([prog], input=names, capture_output=True, text=True)
        lines = r.stdout.splitlines()
        unresolved = {}
        for line in lines:
            w = line.split()
            if w[0] == "NULL":
                unresolved.setdefault(w[1], []).append(w[2])
        if unresolved:
            ok = False
            show("FAIL: required, but NULL from %s" % os.path.basename(prog), set(unresolved),
                 {n: "%s; %s" % (need[n], ", ".join(v)) for n, v in unresolved.items()})
        for line in lines:
            if line.startswith(("DIFFER", "FAIL")):
                ok = False
                print("FAIL (%s): %s" % (os.path.basename(prog), line))
        if r.returncode != 0 and not any(l.startswith("FAIL") for l in lines):
            ok = False
            print("FAIL: %s exited with status %d: %s" % (prog, r.returncode, r.stderr.strip()))
        version = next((l[8:] for l in lines if l.startswith("VERSION ")), None)
        exts = next((l[11:] for l in lines if l.startswith("EXTENSIONS ")), None)
        if version is None or version.split(" ")[0] != claims.version:
            ok = False
            print("FAIL (%s): GL_VERSION is %r, gl_extensions.txt claims %s"
                  % (os.path.basename(prog), version, claims.version))
        if exts is None or exts.split() != claims.extensions:
            ok = False
            print("FAIL (%s): GL_EXTENSIONS is %r, gl_extensions.txt lists %s"
                  % (os.path.basename(prog), exts, " ".join(claims.extensions)))
        elif len(set(exts.split())) != len(exts.split()):
            ok = False
            print("FAIL: GL_EXTENSIONS names an extension twice")

    # A name listed as 'missing' is left out of the name table; once implemented it must come
    # back into it.
    now_there = sorted(n for n in claims.missing if n in exp)
    if now_there:
        ok = False
        print("FAIL: exported now, but still listed as 'missing' in %s (remove them there and "
              "run tools/gen_gl.py): %s" % (gen.INPUT, " ".join(now_there)))

    # For information: what each later version still lacks.
    for fname, num, enums, cmds in reg.features:
        if gen.version_key(claims.version) < gen.version_key(num) <= (1, 5):
            lack = [c for c in cmds if c not in exp]
            print("info: GL %s lacks %d of its %d commands%s%s" % (
                num, len(lack), len(cmds), ": " if lack else "", " ".join(lack)))
    print("%s: %d names (GL %s core, %d extensions) checked against %s and %d program(s)"
          % ("PASS" if ok else "FAIL", len(need), claims.version, len(claims.extensions),
             os.path.basename(lib), len(resolvers)))
    return 0 if ok else 1


def declared(path, prefix):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return set(re.findall(r"^GLAPI\b[^;(]*?\b(%s[A-Z]\w*)\s*\(" % prefix, text, re.M))


def cmd_gl_h(root, nm, lib):
    exp = exported(nm, lib)
    decl = declared(os.path.join(root, "include/GL/gl.h"), "gl")
    decl |= declared(os.path.join(root, "include/GL/osmesa.h"), "OSMesa")
    if len(decl) < 300:
        print("FAIL: only %d GLAPI declarations found in gl.h and osmesa.h: the parser is broken"
              % len(decl))
        return 1
    missing = decl - exp
    if missing:
        show("FAIL: declared by gl.h or osmesa.h, not exported by %s" % os.path.basename(lib),
             missing)
        return 1
    print("PASS: all %d functions gl.h and osmesa.h declare are exported" % len(decl))
    return 0


# Programs for the compile checks. Each is compiled with -Wall -Wextra -Werror -pedantic.
GLAD_STYLE = r"""
/* What glad's generated header does: define gl.h's guard, declare its own types, and make
 * every GL name a macro for a function pointer. A gl.h read afterwards (GLFW includes one)
 * would redeclare glClear as a function and fail to compile. */
#define %(guard)s
typedef unsigned int GLbitfield;
typedef void (*PFNGLCLEARPROC_LOADER)(GLbitfield mask);
extern PFNGLCLEARPROC_LOADER glad_glClear;
#define glClear glad_glClear
#include <GL/gl.h>
#ifdef SOFTGL_GL_H
#error "softgl's gl.h was read although %(guard)s was defined"
#endif
PFNGLCLEARPROC_LOADER glad_glClear;
void softgl_glad_style(void);
void softgl_glad_style(void) { glClear(0); }
"""

PROTOTYPES = r"""
/* gl.h then glext.h with prototypes, as programs that link GL directly include them. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#ifndef SOFTGL_GL_H
#error "not softgl's gl.h"
#endif
/* A later version's prototype and pointer type, and a suffixed alias. */
static PFNGLTEXIMAGE3DPROC const p3d = glTexImage3D;
static PFNGLBLENDEQUATIONEXTPROC const peq = glBlendEquationEXT;
static PFNGLWINDOWPOS2FARBPROC const pwp = glWindowPos2fARB;
int softgl_prototypes(void);
int softgl_prototypes(void) { return p3d != 0 && peq != 0 && pwp != 0; }
"""

LEGACY = r"""
/* GL_GLEXT_LEGACY: gl.h alone, for programs that bring their own glext.h. */
#define GL_GLEXT_LEGACY 1
#include <GL/gl.h>
#ifdef __gl_glext_h_
#error "gl.h included glext.h although GL_GLEXT_LEGACY is defined"
#endif
#ifdef GL_VERSION_1_2
#error "gl.h alone claims all of 1.2"
#endif
/* What gl.h itself declares beyond 1.1: the functions softgl exports. */
static void (*const pat)(GLenum) = glActiveTexture;
static void (*const patarb)(GLenum) = glActiveTextureARB;
int softgl_legacy(void);
int softgl_legacy(void) { return pat != 0 && patarb != 0 && GL_TEXTURE1 == 0x84C1; }
"""


def compile_c(cc, flags, src, work, name):
    path = os.path.join(work, name + ".c")
    with open(path, "w", encoding="utf-8") as f:
        f.write(src)
    r = subprocess.run([cc] + flags + ["-c", path, "-o", os.path.join(work, name + ".o")],
                       capture_output=True, text=True)
    if r.returncode != 0:
        print("FAIL: %s does not compile with %s:" % (path, " ".join([cc] + flags)))
        print("\n".join((r.stdout + r.stderr).splitlines()[:30]))
        return False
    return True


def cmd_compile(root, registry, cc, work):
    need_registry(registry)
    gen = load_gen(root)
    reg = gen.Registry(registry)
    claims = gen.Claims(os.path.join(root, gen.INPUT))
    os.makedirs(work, exist_ok=True)
    inc = "-I" + os.path.join(root, "include")
    ok = True
    for std in ("-std=c99", "-std=c11"):
        flags = [std, "-Wall", "-Wextra", "-Werror", "-pedantic", inc]
        tag = std[5:]
        for guard in ("__gl_h_", "__GL_H__"):
            ok &= compile_c(cc, flags, GLAD_STYLE % {"guard": guard}, work,
                            "glad_%s_%s" % (guard.strip("_"), tag))
        ok &= compile_c(cc, flags, PROTOTYPES, work, "prototypes_" + tag)
        ok &= compile_c(cc, flags, LEGACY, work, "legacy_" + tag)

    # Extension macros: defined for the advertised extensions, for no other one.
    lines = ["#include <GL/gl.h>", "#include <GL/glext.h>"]
    for name in sorted(reg.extension_names):
        if name in claims.extensions:
            lines += ["#ifndef %s" % name, '#error "%s advertised but not defined"' % name, "#endif"]
        else:
            lines += ["#ifdef %s" % name, '#error "%s defined but not implemented"' % name, "#endif"]
    lines += ["int softgl_extension_macros;", ""]
    ok &= compile_c(cc, ["-std=c11", "-Wall", "-Wextra", "-Werror", inc], "\n".join(lines), work,
                    "extension_macros")
    print("%s: glad/GLEW guards, gl.h + glext.h prototypes, GL_GLEXT_LEGACY, and %d extension "
          "macros (%d defined)" % ("PASS" if ok else "FAIL", len(reg.extension_names),
                                   len(claims.extensions)))
    return 0 if ok else 1


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 1
    mode, args = argv[1], argv[2:]
    if mode == "generated" and len(args) == 2:
        return cmd_generated(*args)
    if mode == "names" and len(args) >= 5:
        return cmd_names(args[0], args[1], args[2], args[3], args[4:])
    if mode == "gl_h" and len(args) == 3:
        return cmd_gl_h(*args)
    if mode == "compile" and len(args) == 4:
        return cmd_compile(*args)
    print(__doc__)
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
