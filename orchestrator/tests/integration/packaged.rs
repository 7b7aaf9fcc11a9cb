//! The packaged units and the oscillator system built of them, shared by the orchestrator's
//! integration tests and the `cosim` binary's (which include this file by path).

use std::path::PathBuf;

use orchestrator::ssp::System;

/// The workspace `target/` folder: `CARGO_TARGET_DIR`, or the one this test binary was built
/// in (`target/<profile>/deps/<binary>`).
pub(crate) fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) => PathBuf::from(dir),
        None => {
            let exe = std::env::current_exe().expect("the test binary's path");
            let deps = exe.parent().expect("target/<profile>/deps");
            deps.ancestors().nth(2).expect("target/").to_path_buf()
        }
    }
}

/// `target/fmu/<id>.fmu`, or a failure that says how to build it.
pub(crate) fn packaged_fmu(id: &str) -> PathBuf {
    let path = target_dir().join("fmu").join(format!("{id}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: run `cargo fmu` (it packages every unit, including the test-only \
         ones) before the tests",
        path.display()
    );
    path
}

/// x1' = u1 = x2, x2' = −u2 = −x1 from (1, 0): x1 = cos t, x2 = −sin t; `add` adds a
/// component (a mock, or the packaged FMU).
pub(crate) fn oscillator_of(add: &dyn Fn(&mut System, &str)) -> System {
    let mut system = System::new("oscillator");
    add(&mut system, "p");
    add(&mut system, "q");
    system.connect("p.y", "q.u").unwrap();
    system.connect("q.y", "p.u").unwrap();
    for (name, value) in [("p.a", "0"), ("q.a", "0"), ("q.b", "-1"), ("p.x0", "1")] {
        system.set(name, value, "test").unwrap();
    }
    system
}

/// [`oscillator_of`] two packaged `faulty` units.
pub(crate) fn faulty_oscillator() -> System {
    let fmu = packaged_fmu("faulty");
    oscillator_of(&|system, name| {
        system.add_component(name, &fmu).unwrap();
    })
}
