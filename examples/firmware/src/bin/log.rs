//! isect's values in a defmt log: a ray, the shapes it meets, their hits and a rejected
//! constructor, in f32 and Q16.16, over semihosting. The log is binary; decode it with the
//! ELF:
//!
//! ```text
//! cargo build --release --bin log
//! ../../.ci/qemu run mps2-an386 target/thumbv7em-none-eabihf/release/log \
//!     | defmt-print -e target/thumbv7em-none-eabihf/release/log
//! ```

#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use defmt_semihosting as _;
use isect::fixed_point::Q16;
use isect::scene::{Object, Scene};
use isect::triangle::Triangle;
use isect::{Interval, Plane, Ray, Shape, Sphere, Vec3, q16};

/// A Q16.16 scene as firmware writes one: decimal literals, rounded when the crate is
/// compiled (a value out of range would be a compile error), in flash.
static ROOM: Scene<'static, Q16> = Scene::new(&[
    Object::Sphere(Sphere::new(
        Vec3::new(q16!(0.25), q16!(-0.5), q16!(-5.5)),
        q16!(1.5),
    )),
    Object::Plane(Plane::new(
        Vec3::new(q16!(0.0), q16!(1.0), q16!(0.0)),
        q16!(2.25),
    )),
]);

#[entry]
fn main() -> ! {
    let ray = Ray::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(0.0, 0.0, -1.0));
    let ball = Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0);
    defmt::println!("ray {}", ray);
    defmt::println!("sphere {}", ball);
    defmt::println!("hit {}", ball.closest_hit(&ray, Interval::FORWARD));

    let tri = Triangle::new(
        Vec3::new(-1.0, -1.0, -3.0),
        Vec3::new(1.0, -1.0, -3.0),
        Vec3::new(0.0, 1.0, -3.0),
    );
    defmt::println!("triangle {}", tri);
    defmt::println!("hit {}", tri.closest_hit(&ray, Interval::new(0.0, 10.0)));

    let fixed = Ray::new(
        Vec3::new(q16!(0.25), q16!(-0.5), q16!(0.0)),
        Vec3::new(q16!(0.0), q16!(0.0), q16!(-1.0)),
    );
    defmt::println!(
        "Q16.16 scene hit {}",
        ROOM.closest_hit(&fixed, Interval::FORWARD)
    );
    defmt::println!(
        "rejected {}",
        Sphere::try_new(Vec3::new(q16!(0.0), q16!(0.0), q16!(0.0)), q16!(-1.0))
    );
    defmt::println!("done");
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}
