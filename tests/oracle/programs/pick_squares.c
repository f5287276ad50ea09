/* pick_squares.c - picking in the style of the classic "pick a square" teaching program: a 4x3
 * board of squares, each named with a row name pushed and a column name loaded onto the name
 * stack, is rendered in GL_SELECT mode through gluPickMatrix at several "mouse clicks" (the
 * viewport from glGetIntegerv); every hit record's name list is printed (hit depths are left out:
 * their integer values depend on depth precision), and each picked square's state is cycled, so
 * the final board (drawn in GL_RENDER mode) shows the clicks. */
#include "oracle.h"

enum { kCols = 4, kRows = 3 };
static int gBoard[kRows][kCols];

static void board(GLenum mode)
{
    for (int row = 0; row < kRows; ++row) {
        if (mode == GL_SELECT)
            glLoadName((GLuint)row);
        for (int col = 0; col < kCols; ++col) {
            if (mode == GL_SELECT)
                glPushName((GLuint)col);
            int s = gBoard[row][col];
            glColor3f(s == 1 ? 0.9f : 0.2f, s == 2 ? 0.85f : 0.25f, 0.2f + 0.3f * (float)row);
            glRectf(0.05f + (float)col, 0.05f + (float)row, 0.95f + (float)col, 0.95f + (float)row);
            if (mode == GL_SELECT)
                glPopName();
        }
    }
}

static void pick(int x, int y)
{
    GLuint buffer[256];
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    glSelectBuffer(256, buffer);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), 9.0, 9.0, viewport);
    gluOrtho2D(0.0, kCols, 0.0, kRows);
    board(GL_SELECT);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glFlush();
    GLint hits = glRenderMode(GL_RENDER);
    printf("click %d %d hits %d\n", x, y, hits);
    GLuint *p = buffer;
    for (int h = 0; h < hits; ++h) {
        GLuint names = *p++;
        p += 2; /* z min, z max */
        printf("  names %u:", names);
        for (GLuint k = 0; k < names; ++k)
            printf(" %u", p[k]);
        printf("\n");
        if (names == 2)
            gBoard[p[0]][p[1]] = (gBoard[p[0]][p[1]] + 1) % 3;
        p += names;
    }
}

void draw(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, kCols, 0.0, kRows);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* Clicks in window coordinates with y down, as a mouse callback would get them: inside a
     * square, twice on one square (its state cycles twice), on the corner of four squares (four
     * hits). */
    static const int kClicks[][2] = {{21, 98}, {101, 61}, {101, 61}, {139, 22}, {80, 80}, {59, 21}};
    for (unsigned i = 0; i < sizeof kClicks / sizeof kClicks[0]; ++i)
        pick(kClicks[i][0], kClicks[i][1]);
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    board(GL_RENDER);
}
