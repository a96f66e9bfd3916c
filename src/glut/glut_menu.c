/* glut_menu.c - GLUT pop-up menus as bookkeeping only: menus, their entries and the buttons they
 * are attached to are recorded (glutGet(GLUT_MENU_NUM_ITEMS) answers), but no menu is ever shown,
 * so a menu callback never runs and attached buttons reach the mouse callback as usual. */
#include "glut_internal.h"

#include <stdlib.h>

static sgl_glut_menu *menu_get(int id)
{
    if (id < 1 || id > sgl_glut.menu_count)
        return NULL;
    return sgl_glut.menus[id - 1];
}

static sgl_glut_menu *require_menu(const char *what)
{
    sgl_glut_require_init(what);
    if (!sgl_glut.current_menu)
        sgl_glut_fatal("%s called with no current menu defined", what);
    return sgl_glut.current_menu;
}

int FGAPIENTRY glutCreateMenu(void (*callback)(int))
{
    sgl_glut_require_init("glutCreateMenu");
    sgl_glut_menu **grown = realloc(sgl_glut.menus, (size_t)(sgl_glut.menu_count + 1) * sizeof *grown);
    if (!grown)
        sgl_glut_fatal("out of memory creating a menu");
    sgl_glut.menus = grown;
    sgl_glut_menu *m = sgl_glut_xmalloc(sizeof *m);
    m->id = sgl_glut.menu_count + 1;
    m->callback = callback;
    sgl_glut.menus[sgl_glut.menu_count++] = m;
    sgl_glut.current_menu = m;
    return m->id;
}

static void free_menu(sgl_glut_menu *m)
{
    for (int i = 0; i < m->count; i++)
        free(m->entries[i].label);
    free(m->entries);
    sgl_glut.menus[m->id - 1] = NULL;
    if (sgl_glut.current_menu == m)
        sgl_glut.current_menu = NULL;
    free(m);
}

void sgl_glut_destroy_all_menus(void)
{
    for (int i = 0; i < sgl_glut.menu_count; i++)
        if (sgl_glut.menus[i])
            free_menu(sgl_glut.menus[i]);
}

void FGAPIENTRY glutDestroyMenu(int id)
{
    sgl_glut_require_init("glutDestroyMenu");
    sgl_glut_menu *m = menu_get(id);
    if (!m) {
        sgl_glut_warning("glutDestroyMenu: no menu %d", id);
        return;
    }
    /* detach it from every button it is attached to */
    for (int i = 0; i < sgl_glut.window_count; i++) {
        sgl_glut_window *w = sgl_glut.windows[i];
        for (int b = 0; w && b < 3; b++)
            if (w->menu[b] == id)
                w->menu[b] = 0;
    }
    free_menu(m);
}

int FGAPIENTRY glutGetMenu(void)
{
    sgl_glut_require_init("glutGetMenu");
    return sgl_glut.current_menu ? sgl_glut.current_menu->id : 0;
}

void FGAPIENTRY glutSetMenu(int id)
{
    sgl_glut_require_init("glutSetMenu");
    sgl_glut_menu *m = menu_get(id);
    if (m)
        sgl_glut.current_menu = m;
    else
        sgl_glut_warning("glutSetMenu: no menu %d", id);
}

void *FGAPIENTRY glutGetMenuData(void)
{
    return require_menu("glutGetMenuData")->data;
}

void FGAPIENTRY glutSetMenuData(void *data)
{
    require_menu("glutSetMenuData")->data = data;
}

static void add_entry(sgl_glut_menu *m, const char *label, int value, bool submenu)
{
    struct sgl_glut_menu_entry *grown = realloc(m->entries, (size_t)(m->count + 1) * sizeof *grown);
    if (!grown)
        sgl_glut_fatal("out of memory adding a menu entry");
    m->entries = grown;
    m->entries[m->count].label = sgl_glut_strdup(label);
    m->entries[m->count].value = value;
    m->entries[m->count].submenu = submenu;
    m->count++;
}

void FGAPIENTRY glutAddMenuEntry(const char *label, int value)
{
    add_entry(require_menu("glutAddMenuEntry"), label, value, false);
}

void FGAPIENTRY glutAddSubMenu(const char *label, int sub)
{
    sgl_glut_menu *m = require_menu("glutAddSubMenu");
    if (!menu_get(sub)) {
        sgl_glut_warning("glutAddSubMenu: no menu %d", sub);
        return;
    }
    add_entry(m, label, sub, true);
}

/* items are numbered from 1, as in GLUT */
static struct sgl_glut_menu_entry *item(sgl_glut_menu *m, int i, const char *what)
{
    if (i < 1 || i > m->count) {
        sgl_glut_warning("%s: menu %d has no item %d", what, m->id, i);
        return NULL;
    }
    return &m->entries[i - 1];
}

static void change_item(const char *what, int i, const char *label, int value, bool submenu)
{
    struct sgl_glut_menu_entry *e = item(require_menu(what), i, what);
    if (!e)
        return;
    free(e->label);
    e->label = sgl_glut_strdup(label);
    e->value = value;
    e->submenu = submenu;
}

void FGAPIENTRY glutChangeToMenuEntry(int i, const char *label, int value)
{
    change_item("glutChangeToMenuEntry", i, label, value, false);
}

void FGAPIENTRY glutChangeToSubMenu(int i, const char *label, int sub)
{
    change_item("glutChangeToSubMenu", i, label, sub, true);
}

void FGAPIENTRY glutRemoveMenuItem(int i)
{
    sgl_glut_menu *m = require_menu("glutRemoveMenuItem");
    struct sgl_glut_menu_entry *e = item(m, i, "glutRemoveMenuItem");
    if (!e)
        return;
    free(e->label);
    for (int k = i; k < m->count; k++)
        m->entries[k - 1] = m->entries[k];
    m->count--;
}

static void attach(int button, int id, const char *what)
{
    sgl_glut_window *w = sgl_glut_require_window(what);
    if (id)
        require_menu(what);
    if (button >= GLUT_LEFT_BUTTON && button <= GLUT_RIGHT_BUTTON)
        w->menu[button] = id;
}

void FGAPIENTRY glutAttachMenu(int button)
{
    attach(button, require_menu("glutAttachMenu")->id, "glutAttachMenu");
}

void FGAPIENTRY glutDetachMenu(int button)
{
    attach(button, 0, "glutDetachMenu");
}

void FGAPIENTRY glutMenuDestroyFunc(void (*callback)(void))
{
    require_menu("glutMenuDestroyFunc");
    (void)callback; /* menus are only destroyed explicitly or at exit; nothing is called */
}
