//! A route resized and moved into its hall: every length of the description times one factor
//! (a uniform scale about the route's origin), then turned about that origin (by quarter turns,
//! or by any angle) and shifted, as [`HallPlacement`] places it. The result is a `[route]` table again, so that
//! it is checked, solved and written like any route the user wrote.

use dragon_core::solve::hall_placement::HallPlacement;
use dragon_core::{DVec2, SegmentShape};

use crate::error::ConfigError;
use crate::route::{RouteConfig, table_of};

impl RouteConfig {
    /// This route scaled by `scale` about its origin, then placed by `placement`. A first
    /// spiral's centre and polar start angle are written out, so the moved route does not
    /// rest on their defaults.
    pub fn placed(&self, scale: f64, placement: &HallPlacement) -> Result<Self, ConfigError> {
        let d = self.description()?;
        let turn_deg = placement.rotation_deg();
        let segment = d
            .segments
            .iter()
            .enumerate()
            .map(|(k, shape)| {
                let mut s = shape.scaled(scale);
                if let (
                    0,
                    SegmentShape::SpiralIn {
                        centre_m,
                        start_deg,
                        ..
                    },
                ) = (k, &mut s)
                {
                    *centre_m = Some(placement.to_hall(centre_m.unwrap_or(DVec2::ZERO)));
                    *start_deg = Some(start_deg.unwrap_or(0.0) + turn_deg);
                }
                table_of(&s)
            })
            .collect();
        let start = placement.to_hall(d.start_m * scale);
        Ok(Self {
            start: start.into(),
            heading_deg: d.heading_deg + turn_deg,
            segment,
            ..self.clone()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Config;
    use dragon_core::Route;

    /// The point a fraction `f` of the way along `route`.
    fn along(route: &Route, f: f64) -> DVec2 {
        let s = route.sigma_start_m() + f * route.length_m();
        route.point(route.locate(s).expect("on the route"))
    }

    #[test]
    fn a_placed_route_is_the_route_scaled_turned_and_shifted() {
        let c = Config::from_toml(
            "[route]\nstart = [1.0, 2.0]\n[[route.segment]]\nkind = \"line\"\nlength_m = 4.0\n\
             [[route.segment]]\nkind = \"arc\"\nradius_m = 2.0\nangle_deg = 90.0\n",
            "test",
        )
        .unwrap();
        let p = HallPlacement {
            quarter_turns: 1,
            offset_m: DVec2::new(10.0, 0.0),
            ..HallPlacement::IDENTITY
        };
        let r = c.route_config().placed(2.0, &p).unwrap();
        assert_eq!(r.start, [6.0, 2.0]);
        assert_eq!(r.heading_deg, 90.0);
        let before = c.route_config().description().unwrap().build().unwrap();
        let after = r.description().unwrap().build().unwrap();
        assert!((after.length_m() - 2.0 * before.length_m()).abs() < 1e-12);
        for k in 0..=10 {
            let f = f64::from(k) / 10.0;
            let want = p.to_hall(along(&before, f) * 2.0);
            let got = along(&after, f);
            assert!((want - got).length() < 1e-9, "{want} {got} at {f}");
        }
    }

    #[test]
    fn a_first_spiral_keeps_its_shape_when_turned() {
        let c = Config::default();
        let p = HallPlacement {
            quarter_turns: 3,
            offset_m: DVec2::new(-2.0, 5.0),
            ..HallPlacement::IDENTITY
        };
        let r = c.route_config().placed(0.5, &p).unwrap();
        let before = c.route_config().description().unwrap().build().unwrap();
        let after = r.description().unwrap().build().unwrap();
        for k in 0..=10 {
            let f = f64::from(k) / 10.0;
            let want = p.to_hall(along(&before, f) * 0.5);
            let got = along(&after, f);
            assert!((want - got).length() < 1e-9, "{want} {got} at {f}");
        }
    }

    #[test]
    fn a_route_turned_by_any_angle_is_the_route_turned() {
        for c in [
            Config::default(),
            Config::from_toml(
                "[route]\nstart = [1.0, 2.0]\n[[route.segment]]\nkind = \"line\"\nlength_m = 4.0\n\
                 [[route.segment]]\nkind = \"arc\"\nradius_m = 2.0\nangle_deg = 90.0\n",
                "test",
            )
            .unwrap(),
        ] {
            let p = HallPlacement::turned(0.6, DVec2::new(3.0, -1.0));
            let r = c.route_config().placed(1.5, &p).unwrap();
            let before = c.route_config().description().unwrap().build().unwrap();
            let after = r.description().unwrap().build().unwrap();
            for k in 0..=10 {
                let f = f64::from(k) / 10.0;
                let want = p.to_hall(along(&before, f) * 1.5);
                let got = along(&after, f);
                assert!((want - got).length() < 1e-9, "{want} {got} at {f}");
            }
        }
    }
}
