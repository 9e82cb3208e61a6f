/*
 * view_fault.c - the box of a controller of yours that failed: its whole
 * message, wrapped at its spaces to the box (a status line cuts a long one
 * short), and what happens now: it drove, and a key hands you the wheel with
 * the accelerator off; or it could not take the wheel, and you keep it.
 */
#include "fit.h"
#include "frame.h"
#include "theme.h"
#include "views.h"
#include "widgets.h"

#define FAULT_W_MAX 100              /* the box's width at most: a line reads whole */
#define FAULT_LINES_MAX 24

void view_fault(const struct dash_frame *f)
{
    struct fit_line lines[FAULT_LINES_MAX];
    int w = f->cols - 4 < FAULT_W_MAX ? f->cols - 4 : FAULT_W_MAX;
    int n = fit_wrap(f->fault_text, w - 4, lines, FAULT_LINES_MAX);
    /* The frame, the message, a blank line and two of what happens now;
     * on any screen from 80 x 24 a message of the core's length fits. */
    int room = f->rows - 2 - 5, shown = n < room ? n : room;
    struct rect in;

    if (shown > FAULT_LINES_MAX)
        shown = FAULT_LINES_MAX;
    in = widget_box_centred(shown + 5, w,
                            f->fault_taking ? "your controller cannot take the wheel"
                                            : "your controller failed: you have the wheel",
                            f->unicode);
    for (int i = 0; i < shown; i++)
        widget_text(in.y + i, in.x, in.w, theme_attr(STYLE_VALUE), "%.*s", lines[i].len,
                    f->fault_text + lines[i].from);
    widget_text(in.y + in.h - 2, in.x, in.w, A_NORMAL, "%s",
                f->fault_taking ? "The drive is as it was: you keep the wheel."
                                : "The drive waits here, the accelerator off.");
    widget_text(in.y + in.h - 1, in.x, in.w, theme_attr(STYLE_LABEL), "%s",
                f->fault_taking ? "Any key goes back to the drive."
                                : "Any key takes the wheel and drives on.");
}
