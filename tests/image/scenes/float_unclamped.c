/* float_unclamped.c - a GL_FLOAT colour buffer keeps what GL 1.x would clamp, as Mesa 22.3
 * does: a scissored clear to (1.5, -0.5, 2, 3) stores those values, and additive blending of
 * overlapping F shapes sums past 1 (compared unclamped in hpcmp; the PNG shows them clamped).
 * Fragment colours themselves stay clamped (a colour of 1.8 is drawn as 1), and a logic op,
 * which Mesa ignores on float buffers, leaves the source colour. */
#include "harness.h"
#include "scene_util.h"

static void draw(int w, int h)
{
    glClearColor(0.2f, 0.3f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(w - 64, h - 48, 48, 32);
    glClearColor(1.5f, -0.5f, 2.0f, 3.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    su_pixel_space(w, h);

    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    for (int i = 0; i < 4; i++) {
        glColor4f(0.45f, 0.3f, 0.1f + 0.2f * (float)i, 0.5f);
        su_letter_F(30.3 + 18 * i, 40.3 + 12 * i, 120.4);
    }
    /* Blending onto the over-range clear: dst 1.5 + src. */
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.0f, 1.0f, 0.0f, 0.5f);
    glRectf((float)w - 80.3f, (float)h - 40.3f, (float)w - 30.7f, (float)h - 20.7f);
    glDisable(GL_BLEND);

    /* Over-range vertex colours are clamped before anything else. */
    glColor4f(1.8f, -0.4f, 0.5f, 2.0f);
    glRectf(150.3f, 20.3f, 200.7f, 60.7f);
    /* Logic op on a float buffer: the source is written. */
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor4f(0.25f, 0.75f, 0.5f, 1.0f);
    glRectf(150.3f, 80.3f, 200.7f, 120.7f);
    glDisable(GL_COLOR_LOGIC_OP);
}

const struct scene_desc scene = {.draw = draw, .type = GL_FLOAT};
