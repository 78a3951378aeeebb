/* grit's plugin ABI, in C: a shared library that adds contact models to grit (the `grit` command,
 * libgrit.so, a scene's `contact_model.library`). A plugin includes only this header and links no
 * grit library; it exports one entry,
 *
 *     GRIT_PLUGIN_ENTRY int grit_plugin_entry(const grit_plugin_host* host);
 *
 * which checks host->abi, registers its contact models, wheel drivers and joint drivers through the
 * host's register_* functions and returns 0. A host registers only the kinds it loads the library
 * for (a scene's contact_model.library, wheel.driver.library, a joint's driver.library) and
 * ignores the others.
 * Everything crossing the boundary is plain C: numbers in SI units, arrays of doubles (a 3-vector
 * is three consecutive doubles), no exceptions (a plugin reports bad settings through host->fail).
 * A change to any struct here raises GRIT_PLUGIN_ABI; the host refuses a library built for another. */
#ifndef GRIT_PLUGIN_H
#define GRIT_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C"
{
#endif

#define GRIT_PLUGIN_ABI 1
#define GRIT_PLUGIN_ENTRY __attribute__((visibility("default")))

    /* Coefficients of one material pair (Jelinek et al. 2024, Eqs. 2-13), derived by grit from the
     * pair's and the two materials' properties. */
    typedef struct grit_pair_coeffs
    {
        double e_star;   /* equivalent Young's modulus E*, Pa (Eq. 3) */
        double g_star;   /* equivalent shear modulus G*, Pa */
        double beta;     /* damping ratio of Eq. 6, >= 0 */
        double damp_n;   /* c_n = damp_n sqrt(a m*) (Eqs. 4, 7) */
        double damp_t;   /* c_t = damp_t sqrt(a m*) (Eqs. 9, 10) */
        double mu_s;     /* static friction coefficient */
        double mu_r;     /* rolling friction coefficient */
        double gamma;    /* JKR surface energy, J/m^2 */
        double jkr_c;    /* sqrt(pi gamma / E*), m^(1/2) */
        double jkr_pull; /* 4 sqrt(pi gamma E*), N/m^(3/2) */
        double restitution, static_friction, rolling_friction, surface_energy; /* as given */
    } grit_pair_coeffs;

    /* A batch of contacts: side i is a particle's sphere, side j another sphere or a wall. The model
     * reads the inputs, writes force, rolling_load and touching for every contact, and updates its
     * history (history_size doubles per contact, contiguous, zero for a new contact). */
    typedef struct grit_contact_batch
    {
        size_t count;
        double dt;             /* s the tangential springs advance over (0 at a world's first evaluation) */
        const double* overlap; /* m: > 0 overlapping, < 0 a gap */
        const double* normal;  /* 3 per contact: unit normal from j towards i */
        const double* relative_velocity; /* 3 per contact: v_i - v_j at the contact, end of step, m/s */
        const double* spring_velocity;   /* 3 per contact: the same at mid-step, m/s */
        const double* r_star;            /* equivalent radius (Eq. 2), m */
        const double* m_star;            /* equivalent mass (Eq. 5), kg */
        const uint32_t* pair;            /* index into pairs */
        const grit_pair_coeffs* pairs;
        double* history;
        double* force;        /* 3 per contact: total force on i, N (j receives -force) */
        double* rolling_load; /* mu_r F_load, N (Eq. 11) */
        uint8_t* touching;    /* 1 where the contact carries force this step, else 0 */
    } grit_contact_batch;

    /* The settings a scene (contact_model.settings) or a host gave the model: opaque. */
    typedef struct grit_settings grit_settings;
    typedef struct grit_plugin_host grit_plugin_host;

    /* A contact model type. `create` builds one model from its settings (null after host->fail);
     * the other functions take what it returned. compute is called from several threads at once on
     * different batches: it must not write shared state. */
    typedef struct grit_contact_model_type
    {
        const char* name;        /* as scenes name it, e.g. "linear_spring" */
        const char* description; /* one line: the law and its settings with their units */
        void* (*create)(const grit_plugin_host* host, const grit_settings* settings);
        void (*destroy)(void* model);
        int (*history_size)(const void* model);
        /* Largest separation (m) beyond touch at which the model acts, for a pair and its R* (m). */
        double (*interaction_range)(const void* model, const grit_pair_coeffs* pair, double r_star);
        void (*compute)(const void* model, const grit_contact_batch* batch);
    } grit_contact_model_type;

    /* What a wheel driver sees of the wheel rig at the start of a step, and what it asks for the step
     * (docs/coupling.md): SI units. */
    typedef struct grit_wheel_state
    {
        double time;        /* s since the start */
        double axle_height; /* m */
        double radius;      /* wheel radius, m */
    } grit_wheel_state;

    typedef struct grit_wheel_command
    {
        double carriage_speed;   /* forward speed of the carriage, m/s */
        double omega;            /* axle speed about +y, rad/s */
        int slider_driven;       /* 0: the slider is free (free sinkage) */
        double slider_velocity;  /* wheel velocity along the slider when driven, m/s (< 0 lowers) */
        double max_slider_force; /* N */
    } grit_wheel_command;

    /* A wheel driver type: `command` fills the command for the step starting at state->time (the
     * command arrives zeroed). A driver that keeps state between steps gives its size in doubles and
     * writes and reads it for checkpoints; one without state returns 0 (save/load may be null). */
    typedef struct grit_wheel_driver_type
    {
        const char* name;
        const char* description;
        void* (*create)(const grit_plugin_host* host, const grit_settings* settings);
        void (*destroy)(void* driver);
        void (*command)(void* driver, const grit_wheel_state* state, grit_wheel_command* command);
        size_t (*state_size)(const void* driver);
        void (*save_state)(const void* driver, double* state);
        void (*load_state)(void* driver, const double* state);
    } grit_wheel_driver_type;

    /* What a joint driver asks of its revolute joint for the step starting at a time. */
    typedef struct grit_joint_command
    {
        int torque_mode;   /* 0: a velocity motor; 1: a torque applied directly */
        double speed;      /* rad/s of the joint's body b relative to a (velocity motor) */
        double max_torque; /* N m the velocity motor may use */
        double torque;     /* N m on b about the axis (and its reaction on a), torque mode */
    } grit_joint_command;

    typedef struct grit_joint_driver_type
    {
        const char* name;
        const char* description;
        void* (*create)(const grit_plugin_host* host, const grit_settings* settings);
        void (*destroy)(void* driver);
        void (*command)(void* driver, double time, grit_joint_command* command);
    } grit_joint_driver_type;

    struct grit_plugin_host
    {
        int abi; /* GRIT_PLUGIN_ABI of the host */
        void* registry;
        /* Registers a model type (copied; the strings must live as long as the library). 0: done. */
        int (*register_contact_model)(void* registry, const grit_contact_model_type* type);
        /* Setting `key` as a number: 1 and *value set when given, 0 when absent (*value untouched),
         * -1 when not a number (the host has recorded why, naming the key). Every key given must be
         * read: a key no call asked for is refused after create, as a typo. */
        int (*get_real)(const grit_settings* settings, const char* key, double* value);
        /* Records why create fails (it then returns null); the host reports it with the scene's file. */
        void (*fail)(const grit_settings* settings, const char* message);
        void* wheel_drivers;
        int (*register_wheel_driver)(void* registry, const grit_wheel_driver_type* type);
        void* joint_drivers;
        int (*register_joint_driver)(void* registry, const grit_joint_driver_type* type);
    };

#ifdef __cplusplus
}
#endif

#endif
