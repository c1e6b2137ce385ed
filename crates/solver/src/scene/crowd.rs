//! A one-vesicle scene with a `"suspension"`: a crowd made of its vesicle.
//!
//! ```json
//! { "flow": { "kind": "taylor_green", "vortex_size": 18 }, "capillary": 1.7,
//!   "viscosity_ratio": 10,
//!   "vesicle": { "reduced_area": 0.6, "center": [9, 9] },
//!   "suspension": { "count": 4, "area_fraction": 0.05, "seed": 1 },
//!   "duration": 200, "resolution": { "points": 32, "dt": 0.01, "order": 2 } }
//! ```
//!
//! The generator ([`super::generate`]) places `count` vesicles in a square centred at
//! `vesicle.center`; a class that leaves out its λ or ν takes the scene's `viscosity_ratio`
//! and `vesicle.reduced_area`, so every field a one-vesicle sweep varies (Ca, λ, ν, the centre,
//! the flow) varies the crowd the same way, and `suspension.area_fraction`, `suspension.count`,
//! `suspension.seed` or `suspension.classes.1.viscosity_ratio` are axes like any other. The
//! start angle of `vesicle` is not used: the generator draws every angle. The scene runs as the
//! [`SuspensionScene`] [`Scene::crowd`] makes (fixed Δt, the default repulsion), and a sweep
//! labels it by its ensemble.

use super::generate::Generator;
use super::suspension::{ContactSpec, SuspensionScene};
use super::{Scene, SceneError};

impl Scene {
    /// The suspension this scene stands for, where it has a `suspension`: the generator with
    /// every class's left-out λ and ν taken from the scene and the region centred at
    /// `vesicle.center`, its vesicles placed, the whole checked as a suspension scene (fixed
    /// Δt, starts apart). `None` for one vesicle. Errors name `suspension.…` (or the
    /// suspension scene's field). Cost: the generator's, O(M N²) for a dilute crowd.
    pub fn crowd(&self) -> Result<Option<SuspensionScene>, SceneError> {
        let Some(g) = &self.suspension else {
            return Ok(None);
        };
        if g.center.is_some() {
            return Err(SceneError {
                field: "suspension.center".into(),
                message: "is the scene's vesicle.center in a one-vesicle scene; give the centre there and leave this out".into(),
            });
        }
        let mut made = SuspensionScene {
            flow: self.flow.clone(),
            capillary: self.capillary,
            vesicles: Vec::new(),
            suspension: Some(self.resolved(g)),
            duration: self.duration,
            resolution: self.resolution.clone(),
            output: self.output.clone(),
            contact: ContactSpec::default(),
        };
        made.generate()?;
        made.validate()?;
        Ok(Some(made))
    }

    /// `g` with the scene's λ, ν and centre where it leaves them out.
    fn resolved(&self, g: &Generator) -> Generator {
        let mut g = g.clone();
        g.center = Some(self.vesicle.center);
        for c in &mut g.classes {
            c.viscosity_ratio = c.viscosity_ratio.or(Some(self.viscosity_ratio));
            c.reduced_area = c.reduced_area.or(Some(self.vesicle.reduced_area));
        }
        g
    }

    /// A crowd can be made (see [`Scene::crowd`]).
    pub(super) fn validate_crowd(&self) -> Result<(), SceneError> {
        self.crowd().map(|_| ())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = r#"{ "flow": { "kind": "taylor_green", "vortex_size": 18 },
        "capillary": 1.7, "viscosity_ratio": 10,
        "vesicle": { "reduced_area": 0.65, "center": [9, 9] },
        "suspension": { "count": 4, "area_fraction": 0.05, "seed": 3 },
        "duration": 1, "resolution": { "points": 16, "dt": 0.01, "order": 2 } }"#;

    #[test]
    fn classes_take_the_scenes_lambda_nu_and_centre() {
        let scene = Scene::from_json(SCENE).unwrap();
        let crowd = scene.crowd().unwrap().unwrap();
        assert_eq!(crowd.vesicles.len(), 4);
        assert!(crowd.vesicles.iter().all(|v| v.viscosity_ratio == 10.0));
        assert!(crowd.vesicles.iter().all(|v| v.reduced_area == 0.65));
        // Every centre inside the square of side √(4π/0.05) = 15.85 R around (9, 9).
        let half = 0.5 * (4.0 * std::f64::consts::PI / 0.05_f64).sqrt();
        for v in &crowd.vesicles {
            assert!((v.center[0] - 9.0).abs() < half && (v.center[1] - 9.0).abs() < half);
        }
        // The scene key of a one-vesicle scene is unchanged by the new field (absent).
        let single = SCENE.replace(
            r#""suspension": { "count": 4, "area_fraction": 0.05, "seed": 3 },"#,
            "",
        );
        let text = serde_json::to_string(&Scene::from_json(&single).unwrap()).unwrap();
        assert!(!text.contains("suspension"), "{text}");
    }

    #[test]
    fn a_class_may_set_its_own_lambda() {
        let text = SCENE.replace(
            r#""seed": 3 }"#,
            r#""seed": 3, "classes": [{ "fraction": 0.5 }, { "fraction": 0.5, "viscosity_ratio": 1 }] }"#,
        );
        let crowd = Scene::from_json(&text).unwrap().crowd().unwrap().unwrap();
        let tens = crowd
            .vesicles
            .iter()
            .filter(|v| v.viscosity_ratio == 10.0)
            .count();
        assert_eq!(tens, 2);
    }

    #[test]
    fn a_scene_file_with_vesicle_and_suspension_is_a_crowd() {
        match super::super::suspension::SceneFile::from_json(SCENE).unwrap() {
            super::super::suspension::SceneFile::Single(s) => {
                assert_eq!(s.suspension.as_ref().map(|g| g.count), Some(4));
            }
            _ => panic!("a crowd is a one-vesicle scene"),
        }
    }

    #[test]
    fn bad_crowds_name_their_field() {
        let cases = [
            (SCENE.replace("0.05", "0.6"), "suspension.area_fraction"),
            (
                SCENE.replace(
                    r#""count": 4, "area_fraction": 0.05"#,
                    r#""count": 10, "area_fraction": 0.45"#,
                ),
                "suspension.area_fraction",
            ),
            (
                SCENE.replace(r#""seed": 3"#, r#""seed": 3, "center": [0, 0]"#),
                "suspension.center",
            ),
            (
                SCENE.replace(r#""dt": 0.01,"#, r#""dt": 0.01, "tolerance": 1e-3,"#),
                "resolution.tolerance",
            ),
        ];
        for (text, field) in cases {
            let e = Scene::from_json(&text).unwrap_err();
            assert_eq!(e.field, field, "{e}");
        }
    }
}
