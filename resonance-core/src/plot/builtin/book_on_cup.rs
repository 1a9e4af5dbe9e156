//! The book rocking on a cup.

use crate::binding::drawing_by_name;
use crate::error::Result;
use crate::plot::canvas::Color;
use crate::plot::drawing::ConfigurationDrawing;
use crate::system::System;

/// Attaches the book-on-cup drawing: the cup's rim a circle of `radius` (its body below),
/// the book a `length` by `thickness` rectangle tangent to it, rolled without slipping
/// by `book_angle`, and the contact point.
pub fn draw_book_on_cup<S: System>(sys: &mut S) -> Result<()> {
    let names = ["thickness", "length", "radius", "book_angle", "time"];
    sys.set_configuration_drawing(drawing_by_name(names, |[th, l, r, a, t], canvas| {
        let (s, c) = a.sin_cos();
        // Rolling: the contact moves round the rim, and the book's bottom centre sits
        // r a behind it along the tangent.
        let contact = (r * s, r * c);
        let bottom = (contact.0 - r * a * c, contact.1 + r * a * s);
        let centre = (bottom.0 + th / 2.0 * s, bottom.1 + th / 2.0 * c);
        canvas.polygon([
            (-r, 0.0),
            (-0.8 * r, -2.5 * r),
            (0.8 * r, -2.5 * r),
            (*r, 0.0),
        ]);
        canvas.circle((0.0, 0.0), *r).fill(Color::WHITE);
        canvas.ground((-l / 1.6, -2.5 * r), (l / 1.6, -2.5 * r), 0.01);
        canvas
            .rectangle(centre, *l, *th, -a.to_degrees())
            .fill(Color::LIGHT_GRAY);
        canvas.circle(contact, 0.004).fill(Color::RED);
        canvas
            .text((contact.0 + 0.006, contact.1 - 0.012), "contact")
            .size(14.0);
        canvas.text(
            (-l / 1.6, 0.1),
            format!("t = {:.2} s, book angle = {:.1}°", *t, a.to_degrees()),
        );
        canvas
            .xlim(-l / 1.5, l / 1.5)
            .ylim(-2.5 * r - 0.02, 0.115)
            .xlabel("x [m]")
            .ylabel("y [m]")
            .title("Book on a cup");
    }))
}
