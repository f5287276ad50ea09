/* ribbon_label_stipple.c - a twisted ribbon drawn as one GL_QUAD_STRIP under two-sided lighting
 * (different front and back materials, so the twist shows both), over a polygon-stippled
 * backdrop (a 32x32 diagonal-stripe stipple), with a caption in a small hand-made 8x8 bitmap
 * font drawn by glRasterPos2i + glBitmap using the bitmap's advance, as textbook programs print
 * text without a windowing toolkit. */
#include "oracle.h"

/* 8x8 glyphs, bottom row first (glBitmap's order), for the letters used in the caption. */
static const GLubyte kGlyphG[8] = {0x3c, 0x66, 0x66, 0x6e, 0x60, 0x60, 0x66, 0x3c};
static const GLubyte kGlyphL[8] = {0x7e, 0x60, 0x60, 0x60, 0x60, 0x60, 0x60, 0x60};
static const GLubyte kGlyphI[8] = {0x3c, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x3c};
static const GLubyte kGlyphN[8] = {0x66, 0x66, 0x6e, 0x7e, 0x7e, 0x76, 0x66, 0x66};
static const GLubyte kGlyphT[8] = {0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x7e};

static void caption(void)
{
    const GLubyte *text[5] = {kGlyphG, kGlyphL, kGlyphI, kGlyphN, kGlyphT};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glColor3f(1.0f, 0.95f, 0.3f);
    glRasterPos2i(52, 8);
    for (int i = 0; i < 5; ++i)
        glBitmap(8, 8, 0.0f, 0.0f, 10.0f, 0.0f, text[i]);
    glColor3f(0.3f, 1.0f, 0.9f);
    glRasterPos2i(36, 104);
    for (int i = 4; i >= 0; --i)
        glBitmap(8, 8, 0.0f, 0.0f, 18.0f, 0.0f, text[i]);
}

void draw(void)
{
    glClearColor(0.12f, 0.1f, 0.16f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Backdrop: stippled quad in window coordinates. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, kOracleWidth, 0.0, kOracleHeight, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLubyte stipple[128];
    for (int y = 0; y < 32; ++y)
        for (int b = 0; b < 4; ++b) {
            GLubyte byte = 0;
            for (int bit = 0; bit < 8; ++bit)
                if (((b * 8 + bit + y) / 4) % 2 == 0)
                    byte |= (GLubyte)(0x80 >> bit);
            stipple[y * 4 + b] = byte;
        }
    glPolygonStipple(stipple);
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(0.25f, 0.22f, 0.35f);
    glRecti(0, 0, kOracleWidth, kOracleHeight);
    glDisable(GL_POLYGON_STIPPLE);
    caption();

    /* The ribbon. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)kOracleWidth / kOracleHeight, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.8, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    static const GLfloat front[] = {0.9f, 0.45f, 0.1f, 1.0f}, back[] = {0.15f, 0.5f, 0.9f, 1.0f};
    static const GLfloat spec[] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    oracleStandardLight();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 40; ++i) {
        float s = (float)i / 40.0f;
        float x = -2.2f + 4.4f * s;
        float a = (float)M_PI * 1.25f * s;
        float c = cosf(a), sn = sinf(a);
        /* The ribbon's cross direction (0, c, s) twists about x; its normal is (0, -s, c). */
        glNormal3f(0.0f, -sn, c);
        glVertex3f(x, 0.55f * c, 0.55f * sn);
        glVertex3f(x, -0.55f * c, -0.55f * sn);
    }
    glEnd();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
}
