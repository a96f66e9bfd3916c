#!/usr/bin/env python3
"""gen_gl.py - softgl's GL headers and name tables, generated from the Khronos registry.

Reads the registry (gl.xml, Debian package khronos-api) and src/api/gl_extensions.txt, the
hand-kept list of the version softgl claims and the extensions it implements, and writes:

  include/GL/glext.h     every GL version after 1.1 and every extension of the registry:
                         enumerants, PFN...PROC types and (under GL_GLEXT_PROTOTYPES)
                         prototypes; the GL_<extension> macro only for the extensions softgl
                         implements, so that "#ifdef GL_EXT_texture_env_add" tells the truth
  src/api/proc_table.c   GL_VERSION's number, the GL_EXTENSIONS string and the sorted table of
                         every name OSMesaGetProcAddress / glXGetProcAddress resolve
  src/api/gl_aliases.c   the suffixed names of advertised extensions (glActiveTextureARB...)
                         as thin forwarders to the core function they were promoted to

usage:
  gen_gl.py [--registry gl.xml] [--root DIR]             write the three files
  gen_gl.py --check [--registry gl.xml] [--root DIR]     exit 1 if a checked-in file differs
  gen_gl.py --required [...]                              print the names the claimed version
                                                          and the advertised extensions need
  gen_gl.py --version-commands V [...]                   print the core commands of version V
  gen_gl.py --extensions-all [...]                        print every GL extension's name

Only the Python standard library is used.
"""
import argparse
import os
import re
import sys
import xml.etree.ElementTree as ET

DEFAULT_REGISTRY = "/usr/share/khronos-api/gl.xml"
GLEXT_H = "include/GL/glext.h"
PROC_TABLE_C = "src/api/proc_table.c"
ALIASES_C = "src/api/gl_aliases.c"
GL_H = "include/GL/gl.h"
OSMESA_H = "include/GL/osmesa.h"
INPUT = "src/api/gl_extensions.txt"

# khrplatform.h's portable integer names, spelled with the C99 <stdint.h> / <stddef.h> types
# they stand for on every platform softgl builds on (glext.h must not need KHR/khrplatform.h,
# which softgl does not ship). Pointer-sized types follow gl.h, which uses ptrdiff_t.
KHRONOS_TYPES = {
    "khronos_int8_t": "signed char",
    "khronos_uint8_t": "unsigned char",
    "khronos_int16_t": "short",
    "khronos_uint16_t": "unsigned short",
    "khronos_int32_t": "int32_t",
    "khronos_uint32_t": "uint32_t",
    "khronos_int64_t": "int64_t",
    "khronos_uint64_t": "uint64_t",
    "khronos_float_t": "float",
    "khronos_intptr_t": "ptrdiff_t",
    "khronos_ssize_t": "ptrdiff_t",
}


class Registry:
    """The parts of gl.xml softgl uses: types, enum values, commands, features, extensions."""

    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.types = []  # (name, C text) in registry order
        for t in root.find("types"):
            if t.get("api") not in (None, "gl"):
                continue
            name = t.get("name") or (t.find("name").text if t.find("name") is not None else None)
            self.types.append((name, type_text(t)))
        self.enums = {}  # name -> C token of its value
        for group in root.findall("enums"):
            for e in group.findall("enum"):
                if e.get("api") not in (None, "gl"):
                    continue
                self.enums[e.get("name")] = e.get("value") + (e.get("type") or "")
        self.commands = {}  # name -> (return type, [param text], alias or None)
        for c in root.find("commands"):
            proto = c.find("proto")
            name = proto.find("name").text
            ret = proto_return(proto)
            params = [" ".join("".join(p.itertext()).split()) for p in c.findall("param")]
            alias = c.find("alias")
            self.commands[name] = (ret, params, alias.get("name") if alias is not None else None)
        self.features = []  # (name, number, [enum], [command]) for api gl, in version order
        for f in root.findall("feature"):
            if f.get("api") != "gl":
                continue
            enums, cmds = required(f)
            self.features.append((f.get("name"), f.get("number"), enums, cmds))
        self.features.sort(key=lambda f: version_key(f[1]))
        self.extensions = []  # (name, [enum], [command]) for extensions supported by gl
        for e in root.find("extensions"):
            if "gl" not in (e.get("supported") or "").split("|"):
                continue
            enums, cmds = required(e)
            self.extensions.append((e.get("name"), enums, cmds))
        self.extension_names = {e[0] for e in self.extensions}

    def version_commands(self, number):
        for name, num, enums, cmds in self.features:
            if num == number:
                return cmds
        raise SystemExit("gen_gl.py: gl.xml has no GL version %s" % number)

    def extension(self, name):
        for e in self.extensions:
            if e[0] == name:
                return e
        raise SystemExit("gen_gl.py: gl.xml has no GL extension %s" % name)


def version_key(number):
    return tuple(int(x) for x in number.split("."))


def required(elem):
    """Enums and commands an element requires for the compatibility profile of desktop GL
    (removals only concern the core profile, which softgl does not implement)."""
    enums, cmds = [], []
    for req in elem.findall("require"):
        if req.get("api") not in (None, "gl") or req.get("profile") == "core":
            continue
        for x in req:
            lst = enums if x.tag == "enum" else cmds if x.tag == "command" else None
            if lst is not None and x.get("name") not in lst:
                lst.append(x.get("name"))
    return enums, cmds


def type_text(t):
    parts = [t.text or ""]
    for child in t:
        parts.append("APIENTRY" if child.tag == "apientry" else (child.text or ""))
        parts.append(child.tail or "")
    text = "".join(parts)
    for k, v in KHRONOS_TYPES.items():
        text = re.sub(r"\b%s\b" % k, v, text)
    return text


def proto_return(proto):
    parts = [proto.text or ""]
    for child in proto:
        if child.tag == "name":
            break
        parts.append((child.text or "") + (child.tail or ""))
    return " ".join("".join(parts).split())


class Claims:
    """src/api/gl_extensions.txt: 'version V', 'extension NAME', 'missing NAME' lines; a '#'
    starts a comment (the reasons are written there)."""

    def __init__(self, path):
        self.version = None
        self.extensions = []
        self.missing = []
        with open(path, encoding="utf-8") as f:
            for lineno, line in enumerate(f, 1):
                words = line.split("#", 1)[0].split()
                if not words:
                    continue
                if words[0] == "version" and len(words) == 2:
                    self.version = words[1]
                elif words[0] == "extension" and len(words) == 2:
                    self.extensions.append(words[1])
                elif words[0] == "missing" and len(words) >= 2:
                    self.missing.extend(words[1:])
                else:
                    raise SystemExit("%s:%d: expected 'version V', 'extension NAME' or "
                                     "'missing NAME...'" % (path, lineno))
        if self.version is None:
            raise SystemExit("%s: no 'version' line" % path)


def declared_typedefs(path):
    """Type names gl.h already defines, which glext.h must not define again."""
    with open(path, encoding="utf-8") as f:
        return set(re.findall(r"^typedef\s+[^;(]*?\b(GL\w+)\s*;", f.read(), re.M))


def osmesa_functions(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return sorted(set(re.findall(r"\b(OSMesa[A-Z]\w*)\s*\(", text)))


def required_names(reg, claims):
    """{name: why} for every command softgl must export: each core command of every version up
    to the claimed one, and every command of every advertised extension."""
    need = {}
    for fname, num, enums, cmds in reg.features:
        if version_key(num) <= version_key(claims.version):
            for c in cmds:
                need.setdefault(c, fname)
    for ext in claims.extensions:
        for c in reg.extension(ext)[2]:
            need.setdefault(c, ext)
    return need


def aliases(reg, claims):
    """(suffixed name, core name) for every command of an advertised extension that gl.xml
    marks as an alias of a differently named command: the same function under another name."""
    out = []
    for ext in claims.extensions:
        for c in reg.extension(ext)[2]:
            target = reg.commands[c][2]
            if target and (c, target) not in out:
                out.append((c, target))
    return out


def table_names(reg, claims):
    names = set(required_names(reg, claims)) - set(claims.missing)
    names |= {target for _, target in aliases(reg, claims)}
    return sorted(names)


# ---- glext.h ------------------------------------------------------------------------------------

def c_decl(reg, name):
    ret, params, _ = reg.commands[name]
    plist = ", ".join(params) if params else "void"
    return ret, plist


def gen_glext(reg, claims, gl_h_types):
    out = []
    w = out.append
    w("/*")
    w(" * glext.h - OpenGL versions after 1.1 and OpenGL extensions, for softgl's <GL/gl.h>.")
    w(" *")
    w(" * GENERATED by tools/gen_gl.py from the Khronos registry (gl.xml) and")
    w(" * src/api/gl_extensions.txt; do not edit, run the script (a test compares this file with")
    w(" * its output).")
    w(" *")
    w(" * Like every glext.h it declares the whole registry: each version's and each extension's")
    w(" * enumerants and PFNGL...PROC pointer types, and their prototypes when GL_GLEXT_PROTOTYPES")
    w(" * is defined. Unlike most, it defines the GL_<extension> macro only for the extensions")
    w(" * softgl implements (the ones glGetString(GL_EXTENSIONS) lists), so \"#ifdef\" tests on")
    w(" * extension macros describe the library. Version macros (GL_VERSION_1_2 ...) say that this")
    w(" * header declares the version; glGetString(GL_VERSION) says what the library implements.")
    w(" */")
    w("#ifndef __gl_glext_h_")
    w("#define __gl_glext_h_ 1")
    w("")
    w("#ifdef __cplusplus")
    w('extern "C" {')
    w("#endif")
    w("")
    w("#ifndef APIENTRY")
    w("#define APIENTRY")
    w("#endif")
    w("#ifndef APIENTRYP")
    w("#define APIENTRYP APIENTRY *")
    w("#endif")
    w("#ifndef GLAPI")
    w("#define GLAPI extern")
    w("#endif")
    w("")
    w("/* Fixed-width and pointer-sized types (the registry's khrplatform.h names, spelled in C99). */")
    w("#include <stddef.h>")
    w("#include <stdint.h>")
    w("")
    for name, text in reg.types:
        if name in gl_h_types or name == "khrplatform" or name is None:
            continue
        if name == "GLvoid" or "#include" in text:
            continue
        w(text)
    w("")
    # A command several blocks require (a version and the extension it came from) is declared in
    # the first one only: C99 and C++98 reject a repeated typedef. 1.0 and 1.1 commands that a
    # later version requires again (glGetPointerv in 4.3) are gl.h's.
    seen = set()
    for fname, num, enums, cmds in reg.features:
        if version_key(num) <= (1, 1):
            seen.update(cmds)
    for fname, num, enums, cmds in reg.features:
        if version_key(num) <= (1, 1):
            continue  # declared by gl.h
        block(w, reg, fname, enums, cmds, True, seen)
    for ename, enums, cmds in reg.extensions:
        block(w, reg, ename, enums, cmds, ename in claims.extensions, seen)
    w("#ifdef __cplusplus")
    w("}")
    w("#endif")
    w("")
    w("#endif /* __gl_glext_h_ */")
    return "\n".join(out) + "\n"


def block(w, reg, name, enums, cmds, define, seen):
    cmds = [c for c in cmds if c not in seen]
    seen.update(cmds)
    w("#ifndef %s" % name)
    if define:
        w("#define %s 1" % name)
    else:
        w("/* not implemented by softgl: %s stays undefined */" % name)
    for e in enums:
        if e in reg.enums:
            w("#define %s %s" % (e, reg.enums[e]))
    for c in cmds:
        ret, plist = c_decl(reg, c)
        w("typedef %s (APIENTRYP PFN%sPROC)(%s);" % (ret, c.upper(), plist))
    if cmds:
        w("#ifdef GL_GLEXT_PROTOTYPES")
        for c in cmds:
            ret, plist = c_decl(reg, c)
            sep = "" if ret.endswith("*") else " "
            w("GLAPI %s%sAPIENTRY %s(%s);" % (ret, sep, c, plist))
        w("#endif")
    w("#endif /* %s */" % name)
    w("")


# ---- proc_table.c -------------------------------------------------------------------------------

def project_version(path):
    """softgl's major.minor from CMakeLists.txt's project() line."""
    with open(path, encoding="utf-8") as f:
        m = re.search(r"project\(softgl VERSION (\d+)\.(\d+)", f.read())
    if not m:
        raise SystemExit("%s: no 'project(softgl VERSION x.y...)' line" % path)
    return "%s.%s" % m.groups()


def gen_proc_table(reg, claims, osmesa, project):
    names = sorted(set(table_names(reg, claims)) | set(osmesa))
    out = []
    w = out.append
    w("/* proc_table.c - GL_VERSION, GL_EXTENSIONS and the names OSMesaGetProcAddress resolves.")
    w(" *")
    w(" * GENERATED by tools/gen_gl.py from the Khronos registry (gl.xml) and")
    w(" * src/api/gl_extensions.txt; do not edit, run the script (a test compares this file with")
    w(" * its output). The table holds every core command up to the claimed version, every")
    w(" * command of every advertised extension with the core command it aliases, and the OSMesa")
    w(" * functions; it is sorted by strcmp for a binary search. Function addresses come from the")
    w(" * linker, so a static link resolves names without -rdynamic. */")
    w("#define GL_GLEXT_PROTOTYPES 1")
    w("#include <GL/gl.h>")
    w("#include <GL/glext.h>")
    w("#include <GL/osmesa.h>")
    w("")
    w('#include "proc_table.h"')
    w("")
    w('const char sgl_gl_version_string[] = "%s softgl %s";' % (claims.version, project))
    major, minor = claims.version.split(".")
    w("const int sgl_gl_version_major = %d, sgl_gl_version_minor = %d;" % (int(major), int(minor)))
    w("")
    w("const char sgl_gl_extensions_string[] =")
    exts = claims.extensions
    for i, e in enumerate(exts):
        w('    "%s%s"%s' % (e, " " if i + 1 < len(exts) else "", ";" if i + 1 == len(exts) else ""))
    if not exts:
        w('    "";')
    w("")
    w("const sgl_proc_entry sgl_proc_table[] = {")
    for n in names:
        w('    { "%s", (sgl_proc)%s },' % (n, n))
    w("};")
    w("")
    w("const size_t sgl_proc_table_size = sizeof sgl_proc_table / sizeof sgl_proc_table[0];")
    return "\n".join(out) + "\n"


# ---- gl_aliases.c -------------------------------------------------------------------------------

def gen_aliases(reg, claims):
    out = []
    w = out.append
    w("/* gl_aliases.c - the suffixed names of advertised extensions, as the core functions.")
    w(" *")
    w(" * GENERATED by tools/gen_gl.py from the Khronos registry (gl.xml) and")
    w(" * src/api/gl_extensions.txt; do not edit, run the script (a test compares this file with")
    w(" * its output). gl.xml marks these commands as aliases of the core command they were")
    w(" * promoted to (same semantics, same enumerant values), so each forwards to it: display")
    w(" * lists, errors and queries see one function. */")
    w("#define GL_GLEXT_PROTOTYPES 1")
    w("#include <GL/gl.h>")
    w("#include <GL/glext.h>")
    for name, target in aliases(reg, claims):
        ret, params, _ = reg.commands[name]
        plist = ", ".join(params) if params else "void"
        args = ", ".join(re.findall(r"(\w+)\s*(?:\[[^\]]*\])?$", p)[0] for p in params)
        sep = "" if ret.endswith("*") else " "
        w("")
        w("GLAPI %s%sGLAPIENTRY %s(%s)" % (ret, sep, name, plist))
        w("{")
        w("    %s%s(%s);" % ("" if ret == "void" else "return ", target, args))
        w("}")
    return "\n".join(out) + "\n"


def outputs(reg, claims, root):
    gl_h_types = declared_typedefs(os.path.join(root, GL_H))
    osmesa = osmesa_functions(os.path.join(root, OSMESA_H))
    return {
        GLEXT_H: gen_glext(reg, claims, gl_h_types),
        PROC_TABLE_C: gen_proc_table(reg, claims, osmesa,
                                     project_version(os.path.join(root, "CMakeLists.txt"))),
        ALIASES_C: gen_aliases(reg, claims),
    }


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--registry", default=DEFAULT_REGISTRY, help="path of gl.xml")
    ap.add_argument("--root", default=os.path.dirname(here), help="softgl source tree")
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true", help="compare instead of writing")
    mode.add_argument("--required", action="store_true", help="print the required names")
    mode.add_argument("--version-commands", metavar="V", help="print version V's commands")
    mode.add_argument("--extensions-all", action="store_true", help="print every extension")
    args = ap.parse_args()

    if not os.path.isfile(args.registry):
        print("gen_gl.py: %s not found (Debian package khronos-api)" % args.registry,
              file=sys.stderr)
        return 2
    reg = Registry(args.registry)
    claims = Claims(os.path.join(args.root, INPUT))
    for ext in claims.extensions:
        reg.extension(ext)  # a misspelt name stops here

    if args.required:
        for name, why in sorted(required_names(reg, claims).items()):
            print(name, why)
        return 0
    if args.version_commands:
        print("\n".join(reg.version_commands(args.version_commands)))
        return 0
    if args.extensions_all:
        print("\n".join(sorted(reg.extension_names)))
        return 0

    stale = []
    for rel, text in outputs(reg, claims, args.root).items():
        path = os.path.join(args.root, rel)
        if args.check:
            try:
                with open(path, encoding="utf-8") as f:
                    same = f.read() == text
            except OSError:
                same = False
            if not same:
                stale.append(rel)
        else:
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
    if stale:
        print("FAIL: not what tools/gen_gl.py generates (run it and commit the result): "
              + " ".join(stale))
        return 1
    if args.check:
        print("PASS: glext.h, proc_table.c and gl_aliases.c are what tools/gen_gl.py generates")
    return 0


if __name__ == "__main__":
    sys.exit(main())
