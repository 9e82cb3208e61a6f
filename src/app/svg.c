/* svg.c - an SVG document written element by element (svg.h). */
#include <math.h>
#include <stdio.h>

#include "svg.h"

void svg_escaped(FILE *f, const char *s)
{
    for (const unsigned char *p = (const unsigned char *)s; *p != '\0'; p++) {
        switch (*p) {
        case '&':
            fputs("&amp;", f);
            break;
        case '<':
            fputs("&lt;", f);
            break;
        case '>':
            fputs("&gt;", f);
            break;
        case '"':
            fputs("&quot;", f);
            break;
        case '\'':
            fputs("&apos;", f);
            break;
        default:
            /* XML 1.0 allows tab, line feed and carriage return of the C0 controls. */
            if (*p >= 0x20 || *p == '\t' || *p == '\n' || *p == '\r')
                fputc(*p, f);
            break;
        }
    }
}

void svg_begin(FILE *f, double width, double height, const char *title, const char *style)
{
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", f);
    fprintf(f,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%.0f\" "
            "height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\">\n",
            width, height, width, height);
    fputs("<title>", f);
    svg_escaped(f, title);
    fputs("</title>\n<style>\n", f);
    fputs(style, f);
    fputs("</style>\n", f);
    fprintf(f, "<rect class=\"page\" x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\"/>\n", width,
            height);
}

void svg_end(FILE *f)
{
    fputs("</svg>\n", f);
}

/* class="cls" (nothing for NULL), then the rest of the element's attributes. */
static void put_class(FILE *f, const char *cls)
{
    if (cls != NULL) {
        fputs(" class=\"", f);
        svg_escaped(f, cls);
        fputc('"', f);
    }
}

void svg_group(FILE *f, const char *id, const char *cls)
{
    fputs("<g", f);
    if (id != NULL) {
        fputs(" id=\"", f);
        svg_escaped(f, id);
        fputc('"', f);
    }
    put_class(f, cls);
    fputs(">\n", f);
}

void svg_group_end(FILE *f)
{
    fputs("</g>\n", f);
}

void svg_line(FILE *f, const char *cls, double x1, double y1, double x2, double y2)
{
    fputs("<line", f);
    put_class(f, cls);
    fprintf(f, " x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>\n", x1, y1, x2, y2);
}

void svg_rect(FILE *f, const char *cls, double x, double y, double w, double h)
{
    fputs("<rect", f);
    put_class(f, cls);
    fprintf(f, " x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\"/>\n", x, y, w, h);
}

void svg_rect_fill(FILE *f, const char *cls, double x, double y, double w, double h,
                   const char *fill, const char *title)
{
    fputs("<rect", f);
    put_class(f, cls);
    fprintf(f, " x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"", x, y, w, h);
    svg_escaped(f, fill);
    if (title == NULL) {
        fputs("\"/>\n", f);
        return;
    }
    fputs("\"><title>", f);
    svg_escaped(f, title);
    fputs("</title></rect>\n", f);
}

void svg_circle(FILE *f, const char *cls, double cx, double cy, double r)
{
    fputs("<circle", f);
    put_class(f, cls);
    fprintf(f, " cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\"/>\n", cx, cy, r);
}

void svg_hatch_pattern(FILE *f, const char *id, const char *colour)
{
    fputs("<defs><pattern id=\"", f);
    svg_escaped(f, id);
    fputs("\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\">"
          "<rect width=\"6\" height=\"6\" fill=\"#ffffff\"/>"
          "<path d=\"M0,6 L6,0 M-1,1 L1,-1 M5,7 L7,5\" stroke=\"", f);
    svg_escaped(f, colour);
    fputs("\" stroke-width=\"1\"/></pattern></defs>\n", f);
}

/* points="x,y x,y ..." */
static void put_points(FILE *f, const double *x, const double *y, size_t n)
{
    fputs(" points=\"", f);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%s%.1f,%.1f", i == 0 ? "" : " ", x[i], y[i]);
    fputc('"', f);
}

void svg_polyline(FILE *f, const char *cls, const double *x, const double *y, size_t n)
{
    fputs("<polyline", f);
    put_class(f, cls);
    put_points(f, x, y, n);
    fputs("/>\n", f);
}

void svg_polygon(FILE *f, const char *cls, const double *x, const double *y, size_t n)
{
    fputs("<polygon", f);
    put_class(f, cls);
    put_points(f, x, y, n);
    fputs("/>\n", f);
}

void svg_text(FILE *f, const char *cls, double x, double y, enum svg_anchor anchor, double rotate,
              const char *text)
{
    static const char *const anchors[] = {
        [SVG_START] = "start", [SVG_MIDDLE] = "middle", [SVG_END] = "end"
    };

    fputs("<text", f);
    put_class(f, cls);
    fprintf(f, " x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\"", x, y, anchors[anchor]);
    if (rotate != 0.0)
        fprintf(f, " transform=\"rotate(%.0f %.1f %.1f)\"", rotate, x, y);
    fputc('>', f);
    svg_escaped(f, text);
    fputs("</text>\n", f);
}

size_t svg_ticks(double lo, double hi, int want, double *ticks, size_t max)
{
    double span = hi - lo, raw, mag, step, first;
    size_t n = 0;

    if (!(span > 0.0) || want < 1 || !isfinite(span))
        return 0;
    raw = span / want;
    mag = pow(10.0, floor(log10(raw)));
    step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2.0 * mag : raw / mag < 7.5 ? 5.0 * mag
                                                                                 : 10.0 * mag;
    first = ceil(lo / step - 1e-9) * step;
    for (double v = first; v <= hi + step * 1e-9 && n < max; v = first + step * (double)n) {
        /* -0 reads as "-0" in a label. */
        ticks[n++] = fabs(v) < step * 1e-9 ? 0.0 : v;
    }
    return n;
}
