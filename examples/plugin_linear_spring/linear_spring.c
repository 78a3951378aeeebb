/* A contact-model plugin in plain C: a linear spring F = k delta along the normal (no damping, no
 * friction, no rolling resistance), k from the setting `stiffness` (N/m, default 1e5). It includes
 * only grit/Plugin.h and links no grit library.
 *
 *   cmake -S examples/plugin_linear_spring -B build-plugin -DCMAKE_PREFIX_PATH=<grit prefix>
 *   contact_model: {name: linear_spring, library: build-plugin/liblinear_spring.so,
 *                   settings: {stiffness: 2.0e5}}
 */
#include <grit/Plugin.h>

#include <stdlib.h>

typedef struct
{
    double k; /* N/m */
} linear_spring;

static void* create(const grit_plugin_host* host, const grit_settings* settings)
{
    linear_spring* m = malloc(sizeof *m);
    if (!m) return NULL;
    m->k = 1e5;
    if (host->get_real(settings, "stiffness", &m->k) < 0)
    {
        free(m);
        return NULL;
    }
    if (!(m->k > 0))
    {
        host->fail(settings, "stiffness must be > 0 N/m");
        free(m);
        return NULL;
    }
    return m;
}

static void destroy(void* model)
{
    free(model);
}

static int history_size(const void* model)
{
    (void)model;
    return 0;
}

static double interaction_range(const void* model, const grit_pair_coeffs* pair, double r_star)
{
    (void)model, (void)pair, (void)r_star;
    return 0; /* acts only while touching */
}

static void compute(const void* model, const grit_contact_batch* b)
{
    const double k = ((const linear_spring*)model)->k;
    for (size_t c = 0; c < b->count; ++c)
    {
        const int on = b->overlap[c] > 0;
        for (int d = 0; d < 3; ++d)
            b->force[3 * c + d] = on ? k * b->overlap[c] * b->normal[3 * c + d] : 0.0;
        b->rolling_load[c] = 0;
        b->touching[c] = (uint8_t)on;
    }
}

GRIT_PLUGIN_ENTRY int grit_plugin_entry(const grit_plugin_host* host)
{
    if (host->abi != GRIT_PLUGIN_ABI) return 1;
    const grit_contact_model_type type = {
        "linear_spring", "linear spring F = k delta, setting stiffness (N/m, default 1e5)",
        create,          destroy,
        history_size,    interaction_range,
        compute};
    return host->register_contact_model(host->registry, &type);
}
