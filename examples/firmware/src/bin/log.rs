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
use isect::triangle::Triangle;
use isect::{Interval, Ray, Shape, Sphere, Vec3};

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

    let q = |x: i32| Q16::from_int(x);
    let fixed = Ray::new(Vec3::new(q(0), q(0), q(0)), Vec3::new(q(0), q(0), q(-1)));
    let fixed_ball = Sphere::new(Vec3::new(q(0), q(0), q(-5)), q(1));
    defmt::println!(
        "Q16.16 hit {}",
        fixed_ball.closest_hit(&fixed, Interval::FORWARD)
    );
    defmt::println!(
        "rejected {}",
        Sphere::try_new(Vec3::new(q(0), q(0), q(0)), q(-1))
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
