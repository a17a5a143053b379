# PPO hyperparameters of the hybrid agent (oripixel-train --algo ppo). Keys are SB3 PPO arguments;
# a key left out takes SB3's default. Copy this file and pass it with --hyperparams to change it.
learning_rate: 3.0e-4  # Adam step size
n_steps: 512  # decisions per env per rollout (a rollout is n_steps x n_envs decisions)
batch_size: 128  # decisions per minibatch
n_epochs: 5  # passes over each rollout
gamma: 0.98  # discount per decision (0.25 s): a horizon of about 50 decisions, 12.5 s
gae_lambda: 0.95  # bias-variance trade-off of the advantage estimate
policy_kwargs:
  net_arch: [128, 128]  # hidden layers of the policy and of the value function
  # exploration std exp(-1) = 0.37; the initial mean action is about 0, so the untrained agent is the prior
  log_std_init: -1.0
