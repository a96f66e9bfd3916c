# tests/compat/meson - meson's dependency() finds softgl's compat .pc files (PKG_CONFIG_PATH
# set by meson_test.sh) with the version constraints Mesa-era projects write.
project('softgl-compat-smoke', 'c')
libdir = get_option('compat_libdir')
foreach name : ['osmesa', 'gl', 'glu']
  dep = dependency(name, version: name == 'osmesa' ? '>=8.0' : '>=1.0')
  if dep.get_variable(pkgconfig: 'libdir') != libdir
    error(name + ' resolved to ' + dep.get_variable(pkgconfig: 'libdir') + ', not ' + libdir)
  endif
  message(name + ' ' + dep.version() + ' from ' + libdir)
endforeach
