# SAC hyperparameters of the hybrid agent (oripixel-train --algo sac). Keys are SB3 SAC arguments;
# a key left out takes SB3's default. Copy this file and pass it with --hyperparams to change it.
learning_rate: 3.0e-4  # Adam step size of the actor, both critics and the entropy coefficient
buffer_size: 200000  # transitions the replay buffer holds (2500 training episodes of 20 s, 80 decisions each)
learning_starts: 1000  # decisions (all envs) of uniform random actions before the first update
batch_size: 256  # transitions per gradient step
gamma: 0.98  # discount per decision (0.25 s): a horizon of about 50 decisions, 12.5 s
train_freq: 1  # vector-env steps (n_envs decisions each) between updates
gradient_steps: 1  # gradient steps per update
policy_kwargs:
  net_arch: [128, 128]  # hidden layers of the actor and of each critic
