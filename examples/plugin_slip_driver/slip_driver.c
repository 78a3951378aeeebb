/* Driver plugins in plain C (include/grit/Plugin.h only, no grit library linked):
 *  - wheel driver `ramped_slip`: the wheel rig's axle at omega (rad/s, reached linearly over
 *    ramp_time s) and the carriage at omega r (1 - slip) (Jelinek et al. 2024, Eq. 14), the slider
 *    free; it counts its commands, kept in checkpoints, to show a driver's state;
 *  - joint driver `ramped_speed`: a velocity motor at speed (rad/s, reached over ramp_time s) with
 *    max_torque (N m).
 *
 *   wheel: {driver: {name: ramped_slip, library: libslip_driver.so, settings: {omega: 3, slip: 0.2}}}
 */
#include <grit/Plugin.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct
{
    double omega, slip, ramp; /* rad/s, -, s */
    double commands;          /* commands given so far: the driver's state */
} ramped_slip;

typedef struct
{
    double speed, max_torque, ramp; /* rad/s, N m, s */
} ramped_speed;

/* Reads a required setting; records why and returns 0 when it is missing or not a number. */
static int required(const grit_plugin_host* host, const grit_settings* s, const char* key, double* v)
{
    const int got = host->get_real(s, key, v);
    if (got == 0)
    {
        char message[96];
        snprintf(message, sizeof message, "key '%s' is required", key);
        host->fail(s, message);
    }
    return got == 1;
}

static double ramp_factor(double t, double ramp)
{
    return ramp > 0 ? fmin(1.0, t / ramp) : 1.0;
}

static void* slip_create(const grit_plugin_host* host, const grit_settings* s)
{
    ramped_slip* d = calloc(1, sizeof *d);
    if (!d) return NULL;
    if (!required(host, s, "omega", &d->omega) || !required(host, s, "slip", &d->slip) ||
        host->get_real(s, "ramp_time", &d->ramp) < 0)
    {
        free(d);
        return NULL;
    }
    if (!(d->slip < 1) || d->ramp < 0)
    {
        host->fail(s, "slip must be below 1 and ramp_time >= 0 s");
        free(d);
        return NULL;
    }
    return d;
}

static void slip_command(void* driver, const grit_wheel_state* st, grit_wheel_command* c)
{
    ramped_slip* d = driver;
    c->omega = ramp_factor(st->time, d->ramp) * d->omega;
    c->carriage_speed = c->omega * st->radius * (1 - d->slip); /* Eq. 14 */
    d->commands += 1;
}

static size_t slip_state_size(const void* driver)
{
    (void)driver;
    return 1;
}
static void slip_save(const void* driver, double* state)
{
    state[0] = ((const ramped_slip*)driver)->commands;
}
static void slip_load(void* driver, const double* state)
{
    ((ramped_slip*)driver)->commands = state[0];
}

static void* speed_create(const grit_plugin_host* host, const grit_settings* s)
{
    ramped_speed* d = calloc(1, sizeof *d);
    if (!d) return NULL;
    if (!required(host, s, "speed", &d->speed) || !required(host, s, "max_torque", &d->max_torque) ||
        host->get_real(s, "ramp_time", &d->ramp) < 0)
    {
        free(d);
        return NULL;
    }
    if (!(d->max_torque > 0) || d->ramp < 0)
    {
        host->fail(s, "max_torque must be > 0 N m and ramp_time >= 0 s");
        free(d);
        return NULL;
    }
    return d;
}

static void speed_command(void* driver, double time, grit_joint_command* c)
{
    const ramped_speed* d = driver;
    c->speed = ramp_factor(time, d->ramp) * d->speed;
    c->max_torque = d->max_torque;
}

static void destroy(void* driver)
{
    free(driver);
}

GRIT_PLUGIN_ENTRY int grit_plugin_entry(const grit_plugin_host* host)
{
    if (host->abi != GRIT_PLUGIN_ABI) return 1;
    const grit_wheel_driver_type wheel = {
        "ramped_slip", "axle at omega (rad/s) over ramp_time (s), carriage at omega r (1 - slip)",
        slip_create,   destroy,
        slip_command,  slip_state_size,
        slip_save,     slip_load};
    const grit_joint_driver_type joint = {
        "ramped_speed", "velocity motor at speed (rad/s) over ramp_time (s), max_torque (N m)", speed_create,
        destroy, speed_command};
    int rc = host->register_wheel_driver(host->wheel_drivers, &wheel);
    if (rc == 0) rc = host->register_joint_driver(host->joint_drivers, &joint);
    return rc;
}
