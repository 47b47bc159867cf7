package raytracer.cluster;

import org.apache.spark.SparkConf;

/**
 * The Spark settings this program starts with unless the user sets them: no port of the
 * application accepts a connection that does not know the cluster's secret, and no web UI
 * listens. Stateless.
 */
final class SecureDefaults {

    private SecureDefaults() {
    }

    /**
     * Sets the defaults in {@code conf}.
     *
     * @return null, or why the settings cannot be used (authentication on a cluster without a secret)
     */
    static String apply(SparkConf conf) {
        conf.setIfMissing("spark.master", "local[*]");
        // Authentication of every connection by a shared secret (SASL/AES); in local mode Spark
        // makes a secret of its own for the run.
        conf.setIfMissing("spark.authenticate", "true");
        // The web UI has no authentication of its own: off unless asked for.
        conf.setIfMissing("spark.ui.enabled", "false");
        // Results are handed over and written task by task (ClusterRender), so the driver never
        // holds them all at once: Spark's limit on their sum would only stop long animations.
        conf.setIfMissing("spark.driver.maxResultSize", "0");
        String master = conf.get("spark.master");
        boolean local = master.startsWith("local[") || master.equals("local");
        if (local) {
            // Nothing outside this machine needs to reach a local run's driver.
            conf.setIfMissing("spark.driver.bindAddress", "127.0.0.1");
            conf.setIfMissing("spark.driver.host", "localhost");
        }
        if (conf.getBoolean("spark.authenticate", false) && !local && !master.startsWith("yarn")
                && !master.startsWith("k8s") && !conf.contains("spark.authenticate.secret")) {
            // YARN and Kubernetes hand out a secret of their own; a standalone cluster has one
            // secret that its master, workers and applications share.
            return "spark.authenticate is on and no shared secret is set: give the cluster's secret as "
                    + "spark.authenticate.secret (in a --properties-file readable by you alone), or, on a network "
                    + "you trust, turn authentication off with --conf spark.authenticate=false";
        }
        return null;
    }
}
